<!-- netgen synth split_0_018: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="11.61" y="-6.80" type="priority"/>
    <node id="S2" x="-11.61" y="6.80" type="priority"/>
    <node id="W" x="209.90" y="-122.79" type="dead_end"/>
    <node id="E" x="-182.22" y="133.46" type="dead_end"/>
    <node id="N" x="-70.86" y="-181.91" type="dead_end"/>
    <node id="S" x="8.52" y="218.07" type="dead_end"/>
</nodes>
