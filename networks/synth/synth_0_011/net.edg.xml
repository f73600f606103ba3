<!-- netgen synth synth_0_011: layout cross, control traffic_light -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="12.49" priority="1" width="3.24" spreadType="center" shape="147.14,241.15 0.00,0.00"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="14.16" priority="3" width="3.23" spreadType="right" shape="-214.34,184.49 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="14.16" priority="3" width="3.23" spreadType="right" shape="-0.00,0.00 -214.34,184.49"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="12.23" priority="1" width="3.56" spreadType="right" shape="-30.74,-229.75 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="12.23" priority="1" width="3.56" spreadType="right" shape="0.00,-0.00 -30.74,-229.75"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="16.48" priority="3" width="3.17" spreadType="right" shape="229.00,-75.73 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="16.48" priority="3" width="3.17" spreadType="right" shape="0.00,0.00 229.00,-75.73"/>
</edges>
