<!-- netgen synth synth_0_084: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-218.45" y="126.83" type="dead_end"/>
    <node id="A1" x="139.65" y="-127.85" type="dead_end"/>
    <node id="A2" x="223.12" y="126.13" type="dead_end"/>
</nodes>
