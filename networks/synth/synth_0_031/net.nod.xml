<!-- netgen synth synth_0_031: layout t, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-135.61" y="265.81" type="dead_end"/>
    <node id="A1" x="81.80" y="-207.24" type="dead_end"/>
    <node id="A2" x="-222.80" y="25.86" type="dead_end"/>
</nodes>
