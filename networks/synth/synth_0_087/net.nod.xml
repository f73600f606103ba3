<!-- netgen synth synth_0_087: layout cross, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="58.48" y="270.96" type="dead_end"/>
    <node id="A1" x="-248.00" y="-73.27" type="dead_end"/>
    <node id="A2" x="85.71" y="-245.15" type="dead_end"/>
    <node id="A3" x="238.98" y="69.57" type="dead_end"/>
</nodes>
