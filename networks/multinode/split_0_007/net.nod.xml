<!-- netgen synth split_0_007: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-3.64" y="-19.89" type="allway_stop"/>
    <node id="S2" x="3.64" y="19.89" type="allway_stop"/>
    <node id="W" x="9.36" y="-273.88" type="dead_end"/>
    <node id="E" x="76.58" y="211.10" type="dead_end"/>
    <node id="N" x="-172.75" y="31.01" type="dead_end"/>
    <node id="S" x="192.55" y="-92.82" type="dead_end"/>
</nodes>
