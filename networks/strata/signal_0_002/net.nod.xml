<!-- netgen strata signal_0_002: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="222.57" y="-78.74" type="dead_end"/>
    <node id="A1" x="49.87" y="279.72" type="dead_end"/>
    <node id="A2o" x="-284.82" y="3.27" type="dead_end"/>
    <node id="A2i" x="-284.83" y="-2.02" type="dead_end"/>
    <node id="A3" x="-34.01" y="-219.16" type="dead_end"/>
</nodes>
