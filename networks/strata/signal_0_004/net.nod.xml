<!-- netgen strata signal_0_004: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="75.14" y="290.55" type="dead_end"/>
    <node id="A0i" x="71.98" y="291.35" type="dead_end"/>
    <node id="A1o" x="-284.64" y="61.68" type="dead_end"/>
    <node id="A1i" x="-285.71" y="56.49" type="dead_end"/>
    <node id="A2o" x="-79.54" y="-279.61" type="dead_end"/>
    <node id="A2i" x="-76.73" y="-280.40" type="dead_end"/>
    <node id="A3" x="232.75" y="-12.71" type="dead_end"/>
</nodes>
