<!-- netgen strata slip_0_009: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="130.93" y="168.37" type="dead_end"/>
    <node id="A0o" x="133.28" y="166.51" type="dead_end"/>
    <node id="A1" x="-118.50" y="146.36" type="dead_end"/>
    <node id="A2" x="-138.50" y="-157.24" type="dead_end"/>
    <node id="A3i" x="188.52" y="-139.14" type="dead_end"/>
    <node id="D" x="42.17" y="-29.18" type="priority"/>
    <node id="A3o" x="186.11" y="-142.34" type="dead_end"/>
    <node id="M" x="17.77" y="3.88" type="priority"/>
    <node id="SL" x="141.17" y="160.29" type="dead_end"/>
</nodes>
