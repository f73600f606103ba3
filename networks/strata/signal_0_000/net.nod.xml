<!-- netgen strata signal_0_000: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-166.65" y="177.28" type="dead_end"/>
    <node id="A1" x="-176.93" y="-237.79" type="dead_end"/>
    <node id="A2" x="211.26" y="-156.57" type="dead_end"/>
</nodes>
