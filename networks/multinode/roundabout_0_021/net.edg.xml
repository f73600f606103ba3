<!-- netgen synth roundabout_0_021: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="17.31,24.92 13.35,27.25 9.08,28.95 4.61,29.99 0.03,30.34 -4.54,30.00 -9.02,28.97 -13.29,27.28"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="-13.29,27.28 -17.21,24.99 -20.75,22.13 -23.83,18.79 -26.37,15.01 -28.31,10.91"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="-28.31,10.91 -29.77,5.87 -30.34,0.65 -29.99,-4.58 -28.76,-9.68 -26.66,-14.49"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="-26.66,-14.49 -23.82,-18.79 -20.30,-22.55 -16.20,-25.66 -11.62,-28.03 -6.72,-29.59 -1.61,-30.30 3.53,-30.14 8.58,-29.10"/>
    <edge id="ring4" from="R4" to="R5" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="8.58,-29.10 13.10,-27.37 17.29,-24.94 21.03,-21.87 24.24,-18.25 26.84,-14.16 28.75,-9.71 29.93,-5.01 30.34,-0.19"/>
    <edge id="ring5" from="R5" to="R0" numLanes="1" speed="7.79" priority="3" width="3.21" spreadType="center" shape="30.34,-0.19 29.98,4.70 28.83,9.46 26.93,13.98 24.33,18.13 21.09,21.81 17.31,24.92"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="179.88,120.38 17.31,24.92"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="14.23" priority="1" width="3.21" spreadType="right" shape="17.31,24.92 179.88,120.38"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-19.83,236.82 -13.29,27.28"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-13.29,27.28 -19.83,236.82"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-257.98,44.86 -28.31,10.91"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-28.31,10.91 -257.98,44.86"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-165.10,-121.14 -26.66,-14.49"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="2" speed="14.23" priority="1" width="3.21" spreadType="right" shape="-26.66,-14.49 -165.10,-121.14"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="20.01,-213.36 8.58,-29.10"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="14.23" priority="1" width="3.21" spreadType="right" shape="8.58,-29.10 20.01,-213.36"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="14.23" priority="1" width="3.21" spreadType="right" shape="284.60,15.76 30.34,-0.19"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="2" speed="14.23" priority="1" width="3.21" spreadType="right" shape="30.34,-0.19 284.60,15.76"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
