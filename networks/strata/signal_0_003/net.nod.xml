<!-- netgen strata signal_0_003: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-138.50" y="231.27" type="dead_end"/>
    <node id="A1" x="-262.67" y="-69.14" type="dead_end"/>
    <node id="A2" x="137.42" y="-221.57" type="dead_end"/>
    <node id="A3" x="209.05" y="78.54" type="dead_end"/>
</nodes>
