<!-- netgen synth synth_0_091: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="170.11" y="216.95" type="dead_end"/>
    <node id="A1" x="-204.03" y="-33.58" type="dead_end"/>
    <node id="A2" x="-139.66" y="-207.60" type="dead_end"/>
</nodes>
