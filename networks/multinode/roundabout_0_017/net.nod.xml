<!-- netgen synth roundabout_0_017: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="12.57" y="26.26" type="priority"/>
    <node id="R1" x="-12.90" y="26.10" type="priority"/>
    <node id="R2" x="13.77" y="-25.65" type="priority"/>
    <node id="A0" x="55.75" y="201.21" type="dead_end"/>
    <node id="A1" x="-167.37" y="159.41" type="dead_end"/>
    <node id="A2" x="142.01" y="-218.71" type="dead_end"/>
</nodes>
