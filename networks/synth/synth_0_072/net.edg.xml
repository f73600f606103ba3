<!-- netgen synth synth_0_072: layout t, control allway_stop -->
<edges>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="15.92" priority="3" width="3.35" spreadType="center" shape="0.00,0.00 238.42,-24.72"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="16.49" priority="3" width="3.13" spreadType="right" shape="-245.54,42.54 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="16.49" priority="3" width="3.13" spreadType="right" shape="-0.00,0.00 -245.54,42.54"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="12.67" priority="1" width="3.51" spreadType="right" shape="-60.59,-246.87 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="12.67" priority="1" width="3.51" spreadType="right" shape="0.00,-0.00 -60.59,-246.87"/>
</edges>
