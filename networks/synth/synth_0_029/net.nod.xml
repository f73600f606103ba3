<!-- netgen synth synth_0_029: layout y, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="184.75" y="106.20" type="dead_end"/>
    <node id="A1i" x="-165.32" y="235.08" type="dead_end"/>
    <node id="A1o" x="-160.22" y="237.94" type="dead_end"/>
    <node id="A2" x="-75.84" y="-187.44" type="dead_end"/>
</nodes>
