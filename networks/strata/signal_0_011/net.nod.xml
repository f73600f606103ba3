<!-- netgen strata signal_0_011: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="-158.34" y="256.35" type="dead_end"/>
    <node id="A0i" x="-160.39" y="255.07" type="dead_end"/>
    <node id="A1o" x="-201.62" y="-112.83" type="dead_end"/>
    <node id="A1i" x="-198.99" y="-117.40" type="dead_end"/>
    <node id="A2" x="174.80" y="-237.91" type="dead_end"/>
    <node id="A3" x="247.29" y="102.45" type="dead_end"/>
</nodes>
