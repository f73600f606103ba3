<!-- netgen synth roundabout_0_021: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="17.31" y="24.92" type="priority"/>
    <node id="R1" x="-13.29" y="27.28" type="priority"/>
    <node id="R2" x="-28.31" y="10.91" type="priority"/>
    <node id="R3" x="-26.66" y="-14.49" type="priority"/>
    <node id="R4" x="8.58" y="-29.10" type="priority"/>
    <node id="R5" x="30.34" y="-0.19" type="priority"/>
    <node id="A0" x="179.88" y="120.38" type="dead_end"/>
    <node id="A1" x="-19.83" y="236.82" type="dead_end"/>
    <node id="A2" x="-257.98" y="44.86" type="dead_end"/>
    <node id="A3" x="-165.10" y="-121.14" type="dead_end"/>
    <node id="A4" x="20.01" y="-213.36" type="dead_end"/>
    <node id="A5" x="284.60" y="15.76" type="dead_end"/>
</nodes>
