<!-- netgen strata signal_0_014: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="248.79" y="-28.48" type="dead_end"/>
    <node id="A1" x="9.08" y="218.58" type="dead_end"/>
    <node id="A2" x="-297.49" y="-15.88" type="dead_end"/>
    <node id="A3" x="-26.97" y="-216.97" type="dead_end"/>
</nodes>
