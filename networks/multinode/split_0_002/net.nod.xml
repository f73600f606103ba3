<!-- netgen synth split_0_002: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-6.81" y="-8.51" type="allway_stop"/>
    <node id="S2" x="6.81" y="8.51" type="allway_stop"/>
    <node id="W" x="-134.09" y="-225.41" type="dead_end"/>
    <node id="E" x="165.16" y="136.97" type="dead_end"/>
    <node id="N" x="-152.04" y="122.24" type="dead_end"/>
    <node id="S" x="-174.36" y="171.62" type="dead_end"/>
</nodes>
