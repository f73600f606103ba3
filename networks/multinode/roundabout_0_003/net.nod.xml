<!-- netgen synth roundabout_0_003: roundabout, nodes B2d,B2m,R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="23.39" y="8.42" type="priority"/>
    <node id="R1" x="0.63" y="24.85" type="priority"/>
    <node id="R2" x="-15.63" y="19.34" type="priority"/>
    <node id="R3" x="-23.00" y="-9.43" type="priority"/>
    <node id="R4" x="-12.06" y="-21.74" type="priority"/>
    <node id="R5" x="19.26" y="-15.72" type="priority"/>
    <node id="A0" x="203.03" y="-7.77" type="dead_end"/>
    <node id="A1" x="53.42" y="233.88" type="dead_end"/>
    <node id="A2" x="-80.94" y="178.56" type="dead_end"/>
    <node id="A3" x="-188.08" y="-102.86" type="dead_end"/>
    <node id="A4" x="-193.54" y="-167.61" type="dead_end"/>
    <node id="A5" x="131.91" y="-220.92" type="dead_end"/>
    <node id="B2d" x="-28.91" y="51.72" type="priority"/>
    <node id="B2m" x="-53.46" y="-26.67" type="priority"/>
</nodes>
