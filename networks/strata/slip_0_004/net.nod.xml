<!-- netgen strata slip_0_004: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="95.55" y="177.13" type="dead_end"/>
    <node id="F" x="10.96" y="16.85" type="priority"/>
    <node id="A0o" x="98.18" y="175.69" type="dead_end"/>
    <node id="A0f" x="167.64" y="107.88" type="dead_end"/>
    <node id="A1" x="-154.49" y="86.17" type="dead_end"/>
    <node id="A2" x="-99.91" y="-211.54" type="dead_end"/>
    <node id="A3" x="202.69" y="-132.48" type="dead_end"/>
</nodes>
