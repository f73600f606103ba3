<!-- netgen strata signal_0_006: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="24.07" y="259.67" type="dead_end"/>
    <node id="A1o" x="-272.08" y="30.11" type="dead_end"/>
    <node id="A1i" x="-272.63" y="24.65" type="dead_end"/>
    <node id="A2" x="-38.12" y="-220.92" type="dead_end"/>
    <node id="A3o" x="257.00" y="-98.21" type="dead_end"/>
    <node id="A3i" x="258.90" y="-93.10" type="dead_end"/>
</nodes>
