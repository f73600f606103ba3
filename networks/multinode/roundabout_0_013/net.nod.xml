<!-- netgen synth roundabout_0_013: roundabout, nodes R0,R1,R2,R3,R4 -->
<nodes>
    <node id="R0" x="11.02" y="15.10" type="priority"/>
    <node id="R1" x="-17.51" y="-6.57" type="priority"/>
    <node id="R2" x="-7.82" y="-16.99" type="priority"/>
    <node id="R3" x="6.67" y="-17.47" type="priority"/>
    <node id="R4" x="17.11" y="-7.55" type="priority"/>
    <node id="A0" x="146.64" y="207.15" type="dead_end"/>
    <node id="A1" x="-262.62" y="-69.92" type="dead_end"/>
    <node id="A2" x="-47.35" y="-237.46" type="dead_end"/>
    <node id="A3" x="181.84" y="-188.67" type="dead_end"/>
    <node id="A4" x="209.28" y="-108.31" type="dead_end"/>
</nodes>
