<!-- netgen synth synth_0_011: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="147.14" y="241.15" type="dead_end"/>
    <node id="A1" x="-214.34" y="184.49" type="dead_end"/>
    <node id="A2" x="-30.74" y="-229.75" type="dead_end"/>
    <node id="A3" x="229.00" y="-75.73" type="dead_end"/>
</nodes>
