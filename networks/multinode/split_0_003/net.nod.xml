<!-- netgen synth split_0_003: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="9.85" y="11.88" type="priority"/>
    <node id="S2" x="-9.85" y="-11.88" type="priority"/>
    <node id="W" x="133.87" y="151.35" type="dead_end"/>
    <node id="E" x="-183.84" y="-136.82" type="dead_end"/>
    <node id="N" x="245.56" y="-74.32" type="dead_end"/>
    <node id="S" x="174.11" y="-128.25" type="dead_end"/>
</nodes>
