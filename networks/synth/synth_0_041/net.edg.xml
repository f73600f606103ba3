<!-- netgen synth synth_0_041: layout t, control traffic_light -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="1" speed="16.09" priority="3" width="3.48" spreadType="right" shape="124.35,-253.56 2.33,1.11"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="16.09" priority="3" width="3.48" spreadType="right" shape="-2.33,-1.11 119.69,-255.79"/>
    <edge id="A1_in" from="A1" to="C" numLanes="3" speed="15.82" priority="3" width="3.42" spreadType="right" shape="-91.07,176.83 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="15.82" priority="3" width="3.42" spreadType="right" shape="-0.00,0.00 -91.07,176.83"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="13.06" priority="1" width="3.22" spreadType="right" shape="236.27,-43.28 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="13.06" priority="1" width="3.22" spreadType="right" shape="0.00,0.00 236.27,-43.28"/>
</edges>
