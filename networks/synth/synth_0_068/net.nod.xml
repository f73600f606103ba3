<!-- netgen synth synth_0_068: layout t, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="240.25" y="-99.66" type="dead_end"/>
    <node id="A1" x="-222.18" y="120.18" type="dead_end"/>
    <node id="A2" x="136.82" y="169.08" type="dead_end"/>
</nodes>
