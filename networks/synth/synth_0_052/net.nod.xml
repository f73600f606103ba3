<!-- netgen synth synth_0_052: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="39.30" y="288.43" type="dead_end"/>
    <node id="A0o" x="44.78" y="288.21" type="dead_end"/>
    <node id="A1" x="-194.13" y="-48.07" type="dead_end"/>
    <node id="A2i" x="-124.41" y="-207.46" type="dead_end"/>
    <node id="A2o" x="-126.29" y="-206.32" type="dead_end"/>
    <node id="A3i" x="247.43" y="-153.76" type="dead_end"/>
    <node id="A3o" x="244.26" y="-158.75" type="dead_end"/>
</nodes>
