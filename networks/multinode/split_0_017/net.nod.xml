<!-- netgen synth split_0_017: staggered, nodes S1,S2 -->
<nodes>
    <node id="S1" x="16.66" y="-5.02" type="priority"/>
    <node id="S2" x="-16.66" y="5.02" type="priority"/>
    <node id="W" x="227.36" y="-74.89" type="dead_end"/>
    <node id="E" x="-200.12" y="24.92" type="dead_end"/>
    <node id="N" x="-102.29" y="-211.83" type="dead_end"/>
    <node id="S" x="-29.42" y="216.49" type="dead_end"/>
</nodes>
