<!-- netgen strata signal_0_001: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="214.40" y="19.14" type="dead_end"/>
    <node id="A0i" x="213.91" y="23.98" type="dead_end"/>
    <node id="A1o" x="18.79" y="301.17" type="dead_end"/>
    <node id="A1i" x="15.11" y="301.37" type="dead_end"/>
    <node id="A2" x="-251.89" y="-51.60" type="dead_end"/>
</nodes>
