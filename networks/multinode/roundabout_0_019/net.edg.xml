<!-- netgen synth roundabout_0_019: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.57" priority="3" width="3.36" spreadType="center" shape="6.78,27.83 2.32,28.55 -2.20,28.56 -6.66,27.86 -10.96,26.47 -14.99,24.41 -18.64,21.75"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.57" priority="3" width="3.36" spreadType="center" shape="-18.64,21.75 -21.62,18.80 -24.13,15.44 -26.13,11.75 -27.56,7.81 -28.41,3.70 -28.64,-0.49"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="7.57" priority="3" width="3.36" spreadType="center" shape="-28.64,-0.49 -28.14,-5.36 -26.81,-10.09 -24.70,-14.51 -21.86,-18.51 -18.39,-21.97 -14.37,-24.78 -9.93,-26.87 -5.20,-28.17 -0.32,-28.65 4.57,-28.28 9.32,-27.09 13.81,-25.10 17.89,-22.38 21.44,-19.00 24.37,-15.06 26.58,-10.69 28.01,-6.00 28.62,-1.13 28.40,3.77 27.34,8.56 25.48,13.09 22.87,17.25 19.60,20.90 15.75,23.93 11.43,26.27 6.78,27.83"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="12.28" priority="1" width="3.36" spreadType="right" shape="96.39,253.26 6.78,27.83"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="12.28" priority="1" width="3.36" spreadType="right" shape="6.78,27.83 96.39,253.26"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="12.28" priority="1" width="3.36" spreadType="right" shape="-114.25,166.53 -18.64,21.75"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="12.28" priority="1" width="3.36" spreadType="right" shape="-18.64,21.75 -114.25,166.53"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="12.28" priority="1" width="3.36" spreadType="right" shape="-216.77,-14.62 -28.64,-0.49"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="12.28" priority="1" width="3.36" spreadType="right" shape="-28.64,-0.49 -216.77,-14.62"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
