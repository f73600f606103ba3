<!-- netgen synth split_0_019: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="11.28" y="-20.20" type="priority"/>
    <node id="S2" x="-11.28" y="20.20" type="priority"/>
    <node id="W" x="100.62" y="-207.45" type="dead_end"/>
    <node id="E" x="-152.31" y="194.02" type="dead_end"/>
    <node id="N" x="-150.37" y="-168.80" type="dead_end"/>
    <node id="S" x="125.58" y="207.77" type="dead_end"/>
</nodes>
