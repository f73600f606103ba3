<!-- netgen synth split_0_010: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="-8.88" y="-7.61" type="allway_stop"/>
    <node id="S2" x="8.88" y="7.61" type="allway_stop"/>
    <node id="W" x="-176.62" y="-114.81" type="dead_end"/>
    <node id="E" x="184.32" y="174.00" type="dead_end"/>
    <node id="N" x="-156.18" y="183.39" type="dead_end"/>
    <node id="S" x="-135.70" y="175.56" type="dead_end"/>
</nodes>
