<!-- netgen synth roundabout_0_010: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="18.37" y="15.19" type="priority"/>
    <node id="R1" x="-23.35" y="-4.80" type="priority"/>
    <node id="R2" x="-13.34" y="-19.76" type="priority"/>
    <node id="R3" x="2.34" y="-23.72" type="priority"/>
    <node id="R4" x="17.10" y="-16.60" type="priority"/>
    <node id="R5" x="23.82" y="-0.94" type="priority"/>
    <node id="A0" x="118.27" y="173.24" type="dead_end"/>
    <node id="A1" x="-208.04" y="-9.95" type="dead_end"/>
    <node id="A2" x="-101.27" y="-180.03" type="dead_end"/>
    <node id="A3" x="94.37" y="-227.24" type="dead_end"/>
    <node id="A4" x="188.69" y="-104.51" type="dead_end"/>
    <node id="A5" x="191.06" y="-59.50" type="dead_end"/>
</nodes>
