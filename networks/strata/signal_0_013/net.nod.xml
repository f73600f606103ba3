<!-- netgen strata signal_0_013: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="118.80" y="250.63" type="dead_end"/>
    <node id="A0i" x="116.06" y="251.91" type="dead_end"/>
    <node id="A1o" x="-212.54" y="91.16" type="dead_end"/>
    <node id="A1i" x="-214.31" y="86.93" type="dead_end"/>
    <node id="A2o" x="-141.67" y="-235.88" type="dead_end"/>
    <node id="A2i" x="-138.08" y="-238.00" type="dead_end"/>
    <node id="A3" x="211.81" y="-53.97" type="dead_end"/>
</nodes>
