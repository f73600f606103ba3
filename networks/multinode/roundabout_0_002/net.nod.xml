<!-- netgen synth roundabout_0_002: roundabout, nodes B0d,B0m,R0,R1,R2,R3,R4 -->
<nodes>
    <node id="R0" x="13.02" y="11.71" type="priority"/>
    <node id="R1" x="-13.20" y="11.51" type="priority"/>
    <node id="R2" x="-15.51" y="-8.12" type="priority"/>
    <node id="R3" x="7.18" y="-15.97" type="priority"/>
    <node id="R4" x="17.07" y="-3.92" type="priority"/>
    <node id="A0" x="142.25" y="125.20" type="dead_end"/>
    <node id="A1" x="-206.66" y="129.79" type="dead_end"/>
    <node id="A2" x="-201.21" y="-94.02" type="dead_end"/>
    <node id="A3" x="28.56" y="-202.31" type="dead_end"/>
    <node id="A4" x="262.70" y="-39.59" type="dead_end"/>
    <node id="B0d" x="39.32" y="34.80" type="priority"/>
    <node id="B0m" x="-43.06" y="29.77" type="priority"/>
</nodes>
