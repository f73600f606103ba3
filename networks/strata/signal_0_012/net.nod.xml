<!-- netgen strata signal_0_012: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-134.60" y="162.76" type="dead_end"/>
    <node id="A1o" x="-243.29" y="-146.14" type="dead_end"/>
    <node id="A1i" x="-242.17" y="-148.00" type="dead_end"/>
    <node id="A2" x="111.64" y="-194.68" type="dead_end"/>
</nodes>
