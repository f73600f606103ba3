<!-- netgen synth roundabout_0_009: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="17.57" y="31.46" type="priority"/>
    <node id="R1" x="-22.60" y="28.07" type="priority"/>
    <node id="R2" x="-35.75" y="-4.55" type="priority"/>
    <node id="R3" x="-8.76" y="-34.96" type="priority"/>
    <node id="R4" x="14.75" y="-32.88" type="priority"/>
    <node id="R5" x="36.03" y="-0.53" type="priority"/>
    <node id="A0" x="159.36" y="214.15" type="dead_end"/>
    <node id="A1" x="-233.03" y="135.40" type="dead_end"/>
    <node id="A2" x="-224.44" y="-29.60" type="dead_end"/>
    <node id="A3" x="35.15" y="-266.35" type="dead_end"/>
    <node id="A4" x="45.98" y="-230.55" type="dead_end"/>
    <node id="A5" x="227.62" y="-38.90" type="dead_end"/>
</nodes>
