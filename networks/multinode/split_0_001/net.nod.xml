<!-- netgen synth split_0_001: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="8.98" y="-13.31" type="priority"/>
    <node id="S2" x="-8.98" y="13.31" type="priority"/>
    <node id="W" x="127.20" y="-223.91" type="dead_end"/>
    <node id="E" x="-77.35" y="184.61" type="dead_end"/>
    <node id="N" x="-164.04" y="-86.71" type="dead_end"/>
    <node id="S" x="166.39" y="160.99" type="dead_end"/>
</nodes>
