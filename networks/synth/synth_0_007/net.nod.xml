<!-- netgen synth synth_0_007: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="35.02" y="-203.41" type="dead_end"/>
    <node id="A1" x="21.65" y="292.70" type="dead_end"/>
    <node id="A2" x="-150.40" y="174.54" type="dead_end"/>
</nodes>
