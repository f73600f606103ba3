<!-- netgen synth synth_0_068: layout t, control allway_stop -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="15.27" priority="3" width="3.12" spreadType="right" shape="240.25,-99.66 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="15.27" priority="3" width="3.12" spreadType="right" shape="0.00,0.00 240.25,-99.66"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="15.79" priority="3" width="3.48" spreadType="right" shape="-222.18,120.18 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="15.79" priority="3" width="3.48" spreadType="right" shape="-0.00,0.00 -222.18,120.18"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="11.88" priority="1" width="3.43" spreadType="right" shape="136.82,169.08 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="11.88" priority="1" width="3.43" spreadType="right" shape="0.00,0.00 136.82,169.08"/>
</edges>
