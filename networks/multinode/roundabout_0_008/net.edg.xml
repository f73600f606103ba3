<!-- netgen synth roundabout_0_008: roundabout, nodes R0,R1,R2,R3,R4 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.00" priority="3" width="3.35" spreadType="center" shape="12.78,11.07 10.75,13.05 8.41,14.67 5.84,15.87 3.10,16.62 0.28,16.91"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.00" priority="3" width="3.35" spreadType="center" shape="0.28,16.91 -2.53,16.72 -5.26,16.07 -7.85,14.97 -10.23,13.46 -12.32,11.58 -14.06,9.38 -15.42,6.92 -16.36,4.27 -16.84,1.50"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.00" priority="3" width="3.35" spreadType="center" shape="-16.84,1.50 -16.87,-1.14 -16.48,-3.76 -15.70,-6.28 -14.52,-8.66 -13.00,-10.81 -11.15,-12.71 -9.03,-14.29 -6.69,-15.53"/>
    <edge id="ring3" from="R3" to="R4" numLanes="2" speed="6.00" priority="3" width="3.35" spreadType="center" shape="-6.69,-15.53 -4.20,-16.38 -1.61,-16.83 1.03,-16.88 3.63,-16.51 6.15,-15.75"/>
    <edge id="ring4" from="R4" to="R0" numLanes="2" speed="6.00" priority="3" width="3.35" spreadType="center" shape="6.15,-15.75 8.78,-14.45 11.15,-12.71 13.18,-10.59 14.81,-8.15 16.00,-5.47 16.70,-2.62 16.90,0.31 16.60,3.23 15.79,6.05 14.50,8.69 12.78,11.07"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="2" speed="12.60" priority="1" width="3.35" spreadType="right" shape="248.34,104.38 12.78,11.07"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="12.60" priority="1" width="3.35" spreadType="right" shape="12.78,11.07 248.34,104.38"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="12.60" priority="1" width="3.35" spreadType="right" shape="30.27,262.19 0.28,16.91"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="12.60" priority="1" width="3.35" spreadType="right" shape="0.28,16.91 30.27,262.19"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="12.60" priority="1" width="3.35" spreadType="right" shape="-244.61,65.67 -16.84,1.50"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="12.60" priority="1" width="3.35" spreadType="right" shape="-16.84,1.50 -244.61,65.67"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="12.60" priority="1" width="3.35" spreadType="right" shape="-54.16,-205.72 -6.69,-15.53"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="12.60" priority="1" width="3.35" spreadType="right" shape="-6.69,-15.53 -54.16,-205.72"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="2" speed="12.60" priority="1" width="3.35" spreadType="right" shape="-1.89,-190.00 6.15,-15.75"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="12.60" priority="1" width="3.35" spreadType="right" shape="6.15,-15.75 -1.89,-190.00"/>
    <roundabout nodes="R0 R1 R2 R3 R4" edges="ring0 ring1 ring2 ring3 ring4"/>
</edges>
