<!-- netgen synth roundabout_0_023: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="5.58" y="13.86" type="priority"/>
    <node id="R1" x="-13.62" y="-6.15" type="priority"/>
    <node id="R2" x="4.30" y="-14.31" type="priority"/>
    <node id="A0" x="120.39" y="178.34" type="dead_end"/>
    <node id="A1" x="-151.91" y="-128.70" type="dead_end"/>
    <node id="A2" x="-16.02" y="-267.79" type="dead_end"/>
</nodes>
