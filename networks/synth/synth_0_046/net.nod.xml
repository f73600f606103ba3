<!-- netgen synth synth_0_046: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="-224.72" y="-3.90" type="dead_end"/>
    <node id="A0o" x="-224.28" y="1.52" type="dead_end"/>
    <node id="A1" x="88.83" y="-177.17" type="dead_end"/>
    <node id="A2" x="220.91" y="-57.62" type="dead_end"/>
    <node id="A3i" x="95.23" y="207.19" type="dead_end"/>
    <node id="A3o" x="98.16" y="206.14" type="dead_end"/>
</nodes>
