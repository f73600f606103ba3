<!-- netgen synth synth_0_019: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-232.02" y="-152.41" type="dead_end"/>
    <node id="A1" x="192.05" y="78.30" type="dead_end"/>
    <node id="A2i" x="-37.85" y="-250.86" type="dead_end"/>
    <node id="A2o" x="-42.14" y="-249.44" type="dead_end"/>
</nodes>
