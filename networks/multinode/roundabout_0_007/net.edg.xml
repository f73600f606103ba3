<!-- netgen synth roundabout_0_007: roundabout, nodes R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.24" priority="3" width="3.13" spreadType="center" shape="18.86,4.89 17.83,7.85 16.34,10.60 14.44,13.08 12.16,15.22 9.56,16.97 6.72,18.28"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.24" priority="3" width="3.13" spreadType="center" shape="6.72,18.28 3.68,19.13 0.54,19.47 -2.62,19.30 -5.70,18.63 -8.64,17.46 -11.35,15.84 -13.76,13.79 -15.81,11.39 -17.44,8.68 -18.61,5.75"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.24" priority="3" width="3.13" spreadType="center" shape="-18.61,5.75 -19.33,2.45 -19.46,-0.93 -19.01,-4.28 -17.98,-7.50 -16.41,-10.49 -14.35,-13.17 -11.86,-15.45 -9.01,-17.27 -5.89,-18.57 -2.59,-19.31"/>
    <edge id="ring3" from="R3" to="R0" numLanes="2" speed="6.24" priority="3" width="3.13" spreadType="center" shape="-2.59,-19.31 0.58,-19.47 3.73,-19.12 6.79,-18.26 9.67,-16.91 12.29,-15.12 14.58,-12.92 16.48,-10.38 17.95,-7.57 18.94,-4.55 19.43,-1.41 19.40,1.77 18.86,4.89"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.86" priority="1" width="3.13" spreadType="right" shape="218.84,55.21 18.86,4.89"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="18.86,4.89 218.84,55.21"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="98.22,166.38 6.72,18.28"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="6.72,18.28 98.22,166.38"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="-239.04,74.30 -18.61,5.75"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="-18.61,5.75 -239.04,74.30"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="2" speed="11.86" priority="1" width="3.13" spreadType="right" shape="-127.96,-245.04 -2.59,-19.31"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.86" priority="1" width="3.13" spreadType="right" shape="-2.59,-19.31 -127.96,-245.04"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
