<!-- netgen synth roundabout_0_000: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.23" priority="3" width="3.26" spreadType="center" shape="-10.63,16.27 -13.14,14.32 -15.30,11.99 -17.05,9.34 -18.34,6.44 -19.14,3.36 -19.44,0.20 -19.21,-2.97 -18.47,-6.06 -17.24,-8.98"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.23" priority="3" width="3.26" spreadType="center" shape="-17.24,-8.98 -15.69,-11.47 -13.79,-13.70 -11.57,-15.62 -9.09,-17.18 -6.41,-18.35 -3.58,-19.10 -0.67,-19.42"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="6.23" priority="3" width="3.26" spreadType="center" shape="-0.67,-19.42 2.64,-19.26 5.88,-18.53 8.94,-17.26 11.74,-15.49 14.20,-13.27 16.25,-10.67 17.82,-7.75 18.88,-4.61 19.39,-1.34 19.34,1.97 18.72,5.23 17.56,8.33 15.89,11.19 13.76,13.73 11.23,15.87 8.37,17.54 5.27,18.71 2.02,19.33 -1.30,19.39 -4.57,18.89 -7.71,17.84 -10.63,16.27"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-117.61,250.18 -10.63,16.27"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-10.63,16.27 -117.61,250.18"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-190.17,-73.61 -17.24,-8.98"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-17.24,-8.98 -190.17,-73.61"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-60.73,-255.81 -0.67,-19.42"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="14.41" priority="1" width="3.26" spreadType="right" shape="-0.67,-19.42 -60.73,-255.81"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
