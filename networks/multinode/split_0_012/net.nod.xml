<!-- netgen synth split_0_012: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-9.08" y="-6.77" type="priority"/>
    <node id="S2" x="9.08" y="6.77" type="priority"/>
    <node id="W" x="-177.41" y="-91.78" type="dead_end"/>
    <node id="E" x="189.08" y="113.46" type="dead_end"/>
    <node id="N" x="-97.88" y="173.01" type="dead_end"/>
    <node id="S" x="215.37" y="-107.96" type="dead_end"/>
</nodes>
