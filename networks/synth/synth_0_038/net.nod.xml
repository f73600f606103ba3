<!-- netgen synth synth_0_038: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="190.84" y="40.56" type="dead_end"/>
    <node id="A1" x="-267.53" y="-44.48" type="dead_end"/>
    <node id="A2" x="-164.66" y="-181.28" type="dead_end"/>
</nodes>
