<!-- netgen strata signal_0_010: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-113.88" y="-220.41" type="dead_end"/>
    <node id="A1o" x="193.78" y="-88.44" type="dead_end"/>
    <node id="A1i" x="195.19" y="-85.30" type="dead_end"/>
    <node id="A2" x="190.11" y="217.19" type="dead_end"/>
</nodes>
