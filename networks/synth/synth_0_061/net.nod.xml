<!-- netgen synth synth_0_061: layout y, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-281.02" y="-83.99" type="dead_end"/>
    <node id="A1" x="102.36" y="-263.09" type="dead_end"/>
    <node id="A2" x="66.97" y="284.63" type="dead_end"/>
</nodes>
