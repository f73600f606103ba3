<!-- netgen synth roundabout_0_023: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.00" priority="3" width="3.47" spreadType="center" shape="5.58,13.86 3.16,14.61 0.64,14.93 -1.89,14.82 -4.37,14.29 -6.72,13.35 -8.88,12.02 -10.78,10.35 -12.38,8.37 -13.62,6.16 -14.46,3.77 -14.89,1.27 -14.89,-1.26 -14.46,-3.76 -13.62,-6.15"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.00" priority="3" width="3.47" spreadType="center" shape="-13.62,-6.15 -12.47,-8.24 -11.00,-10.12 -9.25,-11.74 -7.26,-13.06 -5.09,-14.05 -2.79,-14.68 -0.42,-14.94 1.97,-14.81 4.30,-14.31"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="6.00" priority="3" width="3.47" spreadType="center" shape="4.30,-14.31 6.58,-13.42 8.69,-12.16 10.56,-10.57 12.15,-8.70 13.41,-6.59 14.31,-4.31 14.82,-1.90 14.93,0.55 14.64,2.99 13.96,5.34 12.89,7.56 11.48,9.57 9.76,11.32 7.78,12.76 5.58,13.86"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.12" priority="1" width="3.47" spreadType="right" shape="120.39,178.34 5.58,13.86"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.12" priority="1" width="3.47" spreadType="right" shape="5.58,13.86 120.39,178.34"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="11.12" priority="1" width="3.47" spreadType="right" shape="-151.91,-128.70 -13.62,-6.15"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="11.12" priority="1" width="3.47" spreadType="right" shape="-13.62,-6.15 -151.91,-128.70"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.12" priority="1" width="3.47" spreadType="right" shape="-16.02,-267.79 4.30,-14.31"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="11.12" priority="1" width="3.47" spreadType="right" shape="4.30,-14.31 -16.02,-267.79"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
