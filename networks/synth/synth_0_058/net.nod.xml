<!-- netgen synth synth_0_058: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-195.73" y="-92.52" type="dead_end"/>
    <node id="A1i" x="217.59" y="-42.21" type="dead_end"/>
    <node id="A1o" x="217.51" y="-45.33" type="dead_end"/>
    <node id="A2" x="149.47" y="143.64" type="dead_end"/>
    <node id="A3" x="-148.58" y="163.06" type="dead_end"/>
</nodes>
