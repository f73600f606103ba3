<!-- netgen synth synth_0_013: layout cross, control allway_stop -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="11.78" priority="1" width="3.50" spreadType="right" shape="235.90,181.60 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="11.78" priority="1" width="3.50" spreadType="right" shape="0.00,0.00 235.90,181.60"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="14.19" priority="3" width="3.49" spreadType="right" shape="-146.51,193.38 -1.86,-1.38"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="4" speed="14.19" priority="3" width="3.49" spreadType="right" shape="1.86,1.38 -142.78,196.15"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="1" speed="11.34" priority="1" width="3.26" spreadType="right" shape="-191.40,-187.61 1.45,-1.50"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="3" speed="11.34" priority="1" width="3.26" spreadType="right" shape="-1.45,1.50 -194.30,-184.60"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="16.15" priority="3" width="3.57" spreadType="right" shape="169.21,-227.84 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="16.15" priority="3" width="3.57" spreadType="right" shape="0.00,0.00 169.21,-227.84"/>
</edges>
