<!-- netgen synth synth_0_064: layout irregular, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="222.55" y="139.25" type="dead_end"/>
    <node id="A1" x="-261.08" y="83.47" type="dead_end"/>
    <node id="A2" x="-151.55" y="-120.88" type="dead_end"/>
    <node id="A3" x="-112.99" y="-190.52" type="dead_end"/>
    <node id="A4" x="165.35" y="-242.13" type="dead_end"/>
</nodes>
