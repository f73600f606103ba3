<!-- netgen synth synth_0_072: layout t, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="238.42" y="-24.72" type="dead_end"/>
    <node id="A1" x="-245.54" y="42.54" type="dead_end"/>
    <node id="A2" x="-60.59" y="-246.87" type="dead_end"/>
</nodes>
