<!-- netgen synth roundabout_0_011: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="37.40" y="8.35" type="priority"/>
    <node id="R1" x="15.30" y="35.13" type="priority"/>
    <node id="R2" x="-18.98" y="33.29" type="priority"/>
    <node id="R3" x="-37.66" y="7.09" type="priority"/>
    <node id="R4" x="-12.53" y="-36.21" type="priority"/>
    <node id="R5" x="15.39" y="-35.09" type="priority"/>
    <node id="A0" x="215.73" y="78.68" type="dead_end"/>
    <node id="A1" x="114.57" y="193.76" type="dead_end"/>
    <node id="A2" x="-56.77" y="221.10" type="dead_end"/>
    <node id="A3" x="-188.55" y="87.97" type="dead_end"/>
    <node id="A4" x="-126.63" y="-183.86" type="dead_end"/>
    <node id="A5" x="134.24" y="-186.65" type="dead_end"/>
</nodes>
