<!-- netgen synth synth_0_055: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="239.01" y="98.46" type="dead_end"/>
    <node id="A1" x="-68.68" y="237.78" type="dead_end"/>
    <node id="A2" x="-225.13" y="-23.90" type="dead_end"/>
    <node id="A3" x="-28.71" y="-255.59" type="dead_end"/>
</nodes>
