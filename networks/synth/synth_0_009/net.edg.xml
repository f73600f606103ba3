<!-- netgen synth synth_0_009: layout cross, control traffic_light -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="9.80" priority="1" width="3.04" spreadType="right" shape="282.94,-80.97 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="9.80" priority="1" width="3.04" spreadType="right" shape="0.00,0.00 282.94,-80.97"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="15.10" priority="3" width="3.00" spreadType="center" shape="-6.37,260.72 -0.00,0.00"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="8.85" priority="1" width="3.57" spreadType="center" shape="-239.05,-48.90 0.00,-0.00"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="2" speed="14.66" priority="3" width="3.50" spreadType="right" shape="-70.97,-213.00 2.24,-0.77"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="3" speed="14.66" priority="3" width="3.50" spreadType="right" shape="-2.24,0.77 -75.44,-211.46"/>
</edges>
