<!-- netgen strata signal_0_007: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="-129.18" y="214.36" type="dead_end"/>
    <node id="A0i" x="-132.33" y="212.43" type="dead_end"/>
    <node id="A1" x="-239.39" y="-133.44" type="dead_end"/>
    <node id="A2o" x="135.50" y="-249.45" type="dead_end"/>
    <node id="A2i" x="139.85" y="-247.04" type="dead_end"/>
    <node id="A3" x="180.52" y="122.62" type="dead_end"/>
</nodes>
