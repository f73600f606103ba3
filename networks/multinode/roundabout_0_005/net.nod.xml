<!-- netgen synth roundabout_0_005: roundabout, nodes R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="22.07" y="17.23" type="priority"/>
    <node id="R1" x="-26.50" y="9.05" type="priority"/>
    <node id="R2" x="-26.03" y="-10.33" type="priority"/>
    <node id="R3" x="-5.03" y="-27.55" type="priority"/>
    <node id="A0" x="183.57" y="127.55" type="dead_end"/>
    <node id="A1" x="-200.86" y="134.77" type="dead_end"/>
    <node id="A2" x="-246.00" y="-10.42" type="dead_end"/>
    <node id="A3" x="-67.84" y="-227.97" type="dead_end"/>
</nodes>
