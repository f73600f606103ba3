<!-- netgen synth roundabout_0_019: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="6.78" y="27.83" type="priority"/>
    <node id="R1" x="-18.64" y="21.75" type="priority"/>
    <node id="R2" x="-28.64" y="-0.49" type="priority"/>
    <node id="A0" x="96.39" y="253.26" type="dead_end"/>
    <node id="A1" x="-114.25" y="166.53" type="dead_end"/>
    <node id="A2" x="-216.77" y="-14.62" type="dead_end"/>
</nodes>
