<!-- netgen synth roundabout_0_017: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.63" priority="3" width="3.48" spreadType="center" shape="12.57,26.26 8.48,27.85 4.20,28.81 -0.18,29.11 -4.56,28.75 -8.83,27.74 -12.90,26.10"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.63" priority="3" width="3.48" spreadType="center" shape="-12.90,26.10 -17.06,23.59 -20.75,20.42 -23.85,16.69 -26.30,12.49 -28.01,7.94 -28.94,3.17 -29.06,-1.69 -28.38,-6.50 -26.90,-11.13 -24.67,-15.45 -21.76,-19.34 -18.24,-22.69 -14.21,-25.41 -9.79,-27.42 -5.09,-28.66 -0.25,-29.11 4.59,-28.75 9.31,-27.58 13.77,-25.65"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="7.63" priority="3" width="3.48" spreadType="center" shape="13.77,-25.65 17.90,-22.96 21.51,-19.61 24.51,-15.71 26.81,-11.35 28.34,-6.67 29.06,-1.79 28.94,3.13 28.00,7.96 26.26,12.57 23.76,16.82 20.59,20.58 16.82,23.76 12.57,26.26"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="15.64" priority="1" width="3.48" spreadType="right" shape="55.75,201.21 12.57,26.26"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="15.64" priority="1" width="3.48" spreadType="right" shape="12.57,26.26 55.75,201.21"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="15.64" priority="1" width="3.48" spreadType="right" shape="-167.37,159.41 -12.90,26.10"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="15.64" priority="1" width="3.48" spreadType="right" shape="-12.90,26.10 -167.37,159.41"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="15.64" priority="1" width="3.48" spreadType="right" shape="142.01,-218.71 13.77,-25.65"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="15.64" priority="1" width="3.48" spreadType="right" shape="13.77,-25.65 142.01,-218.71"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
