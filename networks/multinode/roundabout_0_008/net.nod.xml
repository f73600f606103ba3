<!-- netgen synth roundabout_0_008: roundabout, nodes R0,R1,R2,R3,R4 -->
<nodes>
    <node id="R0" x="12.78" y="11.07" type="priority"/>
    <node id="R1" x="0.28" y="16.91" type="priority"/>
    <node id="R2" x="-16.84" y="1.50" type="priority"/>
    <node id="R3" x="-6.69" y="-15.53" type="priority"/>
    <node id="R4" x="6.15" y="-15.75" type="priority"/>
    <node id="A0" x="248.34" y="104.38" type="dead_end"/>
    <node id="A1" x="30.27" y="262.19" type="dead_end"/>
    <node id="A2" x="-244.61" y="65.67" type="dead_end"/>
    <node id="A3" x="-54.16" y="-205.72" type="dead_end"/>
    <node id="A4" x="-1.89" y="-190.00" type="dead_end"/>
</nodes>
