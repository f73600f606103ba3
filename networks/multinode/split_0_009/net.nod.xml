<!-- netgen synth split_0_009: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-16.66" y="0.51" type="priority"/>
    <node id="S2" x="16.66" y="-0.51" type="priority"/>
    <node id="W" x="-243.81" y="-51.01" type="dead_end"/>
    <node id="E" x="224.69" y="19.12" type="dead_end"/>
    <node id="N" x="-104.96" y="234.25" type="dead_end"/>
    <node id="S" x="-10.02" y="-177.07" type="dead_end"/>
</nodes>
