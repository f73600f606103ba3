<!-- netgen synth roundabout_0_007: roundabout, nodes R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="18.86" y="4.89" type="priority"/>
    <node id="R1" x="6.72" y="18.28" type="priority"/>
    <node id="R2" x="-18.61" y="5.75" type="priority"/>
    <node id="R3" x="-2.59" y="-19.31" type="priority"/>
    <node id="A0" x="218.84" y="55.21" type="dead_end"/>
    <node id="A1" x="98.22" y="166.38" type="dead_end"/>
    <node id="A2" x="-239.04" y="74.30" type="dead_end"/>
    <node id="A3" x="-127.96" y="-245.04" type="dead_end"/>
</nodes>
