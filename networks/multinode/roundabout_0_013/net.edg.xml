<!-- netgen synth roundabout_0_013: roundabout, nodes R0,R1,R2,R3,R4 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.12" priority="3" width="3.26" spreadType="center" shape="11.02,15.10 8.30,16.76 5.33,17.92 2.21,18.57 -0.98,18.67 -4.14,18.24 -7.17,17.27 -10.00,15.80 -12.54,13.87 -14.71,11.54 -16.46,8.87 -17.73,5.95 -18.48,2.85 -18.70,-0.33 -18.37,-3.50 -17.51,-6.57"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.12" priority="3" width="3.26" spreadType="center" shape="-17.51,-6.57 -16.27,-9.21 -14.64,-11.63 -12.65,-13.77 -10.36,-15.57 -7.82,-16.99"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="6.12" priority="3" width="3.26" spreadType="center" shape="-7.82,-16.99 -5.02,-18.01 -2.10,-18.58 0.87,-18.68 3.82,-18.30 6.67,-17.47"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="6.12" priority="3" width="3.26" spreadType="center" shape="6.67,-17.47 9.34,-16.20 11.77,-14.53 13.91,-12.49 15.70,-10.15 17.11,-7.55"/>
    <edge id="ring4" from="R4" to="R0" numLanes="1" speed="6.12" priority="3" width="3.26" spreadType="center" shape="17.11,-7.55 18.13,-4.56 18.64,-1.43 18.62,1.73 18.06,4.85 16.98,7.83 15.42,10.58 13.41,13.03 11.02,15.10"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="146.64,207.15 11.02,15.10"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="14.02" priority="1" width="3.26" spreadType="right" shape="11.02,15.10 146.64,207.15"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="-262.62,-69.92 -17.51,-6.57"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="14.02" priority="1" width="3.26" spreadType="right" shape="-17.51,-6.57 -262.62,-69.92"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="-47.35,-237.46 -7.82,-16.99"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="-7.82,-16.99 -47.35,-237.46"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="181.84,-188.67 6.67,-17.47"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="6.67,-17.47 181.84,-188.67"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="14.02" priority="1" width="3.26" spreadType="right" shape="209.28,-108.31 17.11,-7.55"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="14.02" priority="1" width="3.26" spreadType="right" shape="17.11,-7.55 209.28,-108.31"/>
    <roundabout nodes="R0 R1 R2 R3 R4" edges="ring0 ring1 ring2 ring3 ring4"/>
</edges>
