<!-- netgen synth roundabout_0_014: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.88" priority="3" width="3.42" spreadType="center" shape="0.71,23.69 -3.05,23.50 -6.74,22.72 -10.25,21.37 -13.51,19.47 -16.43,17.08 -18.93,14.27 -20.95,11.09 -22.44,7.63 -23.37,3.97 -23.70,0.22"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.88" priority="3" width="3.42" spreadType="center" shape="-23.70,0.22 -23.41,-3.71 -22.47,-7.54 -20.91,-11.16 -18.77,-14.47 -16.11,-17.38 -13.01,-19.81 -9.55,-21.69"/>
    <edge id="ring2" from="R2" to="R0" numLanes="2" speed="6.88" priority="3" width="3.42" spreadType="center" shape="-9.55,-21.69 -5.79,-22.98 -1.87,-23.63 2.11,-23.61 6.02,-22.92 9.77,-21.59 13.24,-19.66 16.34,-17.17 18.98,-14.19 21.09,-10.82 22.60,-7.15 23.47,-3.27 23.69,0.70 23.24,4.65 22.14,8.47 20.41,12.05 18.11,15.29 15.30,18.10 12.06,20.40 8.48,22.13 4.66,23.24 0.71,23.69"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="2" speed="11.57" priority="1" width="3.42" spreadType="right" shape="-6.64,222.84 0.71,23.69"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="11.57" priority="1" width="3.42" spreadType="right" shape="0.71,23.69 -6.64,222.84"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="2" speed="11.57" priority="1" width="3.42" spreadType="right" shape="-223.00,-83.40 -23.70,0.22"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="11.57" priority="1" width="3.42" spreadType="right" shape="-23.70,0.22 -223.00,-83.40"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.57" priority="1" width="3.42" spreadType="right" shape="-132.74,-229.91 -9.55,-21.69"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="11.57" priority="1" width="3.42" spreadType="right" shape="-9.55,-21.69 -132.74,-229.91"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
