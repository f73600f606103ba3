<!-- netgen synth synth_0_092: layout cross, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-206.31" y="-185.89" type="dead_end"/>
    <node id="A1" x="110.47" y="-182.12" type="dead_end"/>
    <node id="A2" x="138.33" y="209.05" type="dead_end"/>
    <node id="A3i" x="-167.16" y="216.10" type="dead_end"/>
    <node id="A3o" x="-165.17" y="217.62" type="dead_end"/>
</nodes>
