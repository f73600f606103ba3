<!-- netgen strata signal_0_009: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="123.38" y="-191.21" type="dead_end"/>
    <node id="A0i" x="127.73" y="-188.33" type="dead_end"/>
    <node id="A1o" x="162.38" y="173.71" type="dead_end"/>
    <node id="A1i" x="158.39" y="177.36" type="dead_end"/>
    <node id="A2" x="-169.12" y="226.88" type="dead_end"/>
    <node id="A3o" x="-180.73" y="-158.98" type="dead_end"/>
    <node id="A3i" x="-177.54" y="-162.53" type="dead_end"/>
</nodes>
