<!-- netgen strata signal_0_008: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="190.15" y="-228.85" type="dead_end"/>
    <node id="A0i" x="193.54" y="-225.99" type="dead_end"/>
    <node id="A1o" x="143.24" y="177.49" type="dead_end"/>
    <node id="A1i" x="140.37" y="179.76" type="dead_end"/>
    <node id="A2o" x="-164.77" y="152.74" type="dead_end"/>
    <node id="A2i" x="-166.93" y="150.39" type="dead_end"/>
</nodes>
