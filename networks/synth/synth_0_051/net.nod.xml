<!-- netgen synth synth_0_051: layout cross, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0i" x="135.47" y="-166.68" type="dead_end"/>
    <node id="A0o" x="132.56" y="-169.53" type="dead_end"/>
    <node id="A1" x="202.87" y="13.95" type="dead_end"/>
    <node id="A2" x="-147.14" y="242.36" type="dead_end"/>
    <node id="A3" x="-256.99" y="-120.88" type="dead_end"/>
</nodes>
