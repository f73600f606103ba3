<!-- netgen synth synth_0_089: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="-177.58" y="94.84" type="dead_end"/>
    <node id="A0o" x="-175.33" y="98.93" type="dead_end"/>
    <node id="A1" x="-138.43" y="-256.44" type="dead_end"/>
    <node id="A2" x="50.90" y="-193.21" type="dead_end"/>
    <node id="A3i" x="252.82" y="-44.51" type="dead_end"/>
    <node id="A3o" x="252.13" y="-48.25" type="dead_end"/>
    <node id="A4" x="216.44" y="25.50" type="dead_end"/>
    <node id="A5" x="-49.36" y="196.80" type="dead_end"/>
</nodes>
