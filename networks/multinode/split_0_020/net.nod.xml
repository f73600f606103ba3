<!-- netgen synth split_0_020: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="3.03" y="20.74" type="allway_stop"/>
    <node id="S2" x="-3.03" y="-20.74" type="allway_stop"/>
    <node id="W" x="20.35" y="218.27" type="dead_end"/>
    <node id="E" x="-66.43" y="-187.02" type="dead_end"/>
    <node id="N" x="215.79" y="77.30" type="dead_end"/>
    <node id="S" x="-178.01" y="39.01" type="dead_end"/>
</nodes>
