<!-- netgen synth split_0_023: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-19.36" y="2.59" type="allway_stop"/>
    <node id="S2" x="19.36" y="-2.59" type="allway_stop"/>
    <node id="W" x="-219.73" y="49.39" type="dead_end"/>
    <node id="E" x="224.69" y="3.38" type="dead_end"/>
    <node id="N" x="38.22" y="176.22" type="dead_end"/>
    <node id="S" x="56.03" y="193.54" type="dead_end"/>
</nodes>
