<!-- netgen synth split_0_013: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="15.22" y="-10.52" type="priority"/>
    <node id="S2" x="-15.22" y="10.52" type="priority"/>
    <node id="W" x="187.70" y="-106.90" type="dead_end"/>
    <node id="E" x="-195.13" y="138.36" type="dead_end"/>
    <node id="N" x="-29.80" y="-216.98" type="dead_end"/>
    <node id="S" x="190.82" y="131.77" type="dead_end"/>
</nodes>
