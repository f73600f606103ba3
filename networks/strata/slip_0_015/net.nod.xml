<!-- netgen strata slip_0_015: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="-110.06" y="216.09" type="dead_end"/>
    <node id="A0o" x="-107.38" y="217.44" type="dead_end"/>
    <node id="A1" x="-238.13" y="-103.73" type="dead_end"/>
    <node id="A2" x="113.45" y="-130.73" type="dead_end"/>
    <node id="A3i" x="172.18" y="149.19" type="dead_end"/>
    <node id="D" x="45.23" y="41.13" type="priority"/>
    <node id="A3o" x="174.77" y="146.15" type="dead_end"/>
    <node id="M" x="3.30" y="13.36" type="priority"/>
    <node id="SL" x="-100.73" y="220.77" type="dead_end"/>
</nodes>
