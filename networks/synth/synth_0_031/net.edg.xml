<!-- netgen synth synth_0_031: layout t, control allway_stop -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="1" speed="14.09" priority="3" width="3.51" spreadType="right" shape="-135.61,265.81 -0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.09" priority="3" width="3.51" spreadType="right" shape="-0.00,0.00 -135.61,265.81"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="15.21" priority="3" width="3.13" spreadType="right" shape="81.80,-207.24 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="15.21" priority="3" width="3.13" spreadType="right" shape="0.00,0.00 81.80,-207.24"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="10.52" priority="1" width="3.10" spreadType="right" shape="-222.80,25.86 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="10.52" priority="1" width="3.10" spreadType="right" shape="-0.00,0.00 -222.80,25.86"/>
</edges>
