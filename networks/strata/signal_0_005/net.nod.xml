<!-- netgen strata signal_0_005: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="272.57" y="-105.38" type="dead_end"/>
    <node id="A1" x="64.83" y="284.36" type="dead_end"/>
    <node id="A2" x="-217.25" y="84.38" type="dead_end"/>
</nodes>
