<!-- netgen synth synth_0_087: layout cross, control allway_stop -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="11.73" priority="1" width="3.47" spreadType="right" shape="58.48,270.96 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="11.73" priority="1" width="3.47" spreadType="right" shape="0.00,0.00 58.48,270.96"/>
    <edge id="A1_in" from="A1" to="C" numLanes="4" speed="15.85" priority="3" width="3.45" spreadType="right" shape="-248.00,-73.27 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="15.85" priority="3" width="3.45" spreadType="right" shape="0.00,-0.00 -248.00,-73.27"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="10.99" priority="1" width="3.28" spreadType="right" shape="85.71,-245.15 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="10.99" priority="1" width="3.28" spreadType="right" shape="0.00,0.00 85.71,-245.15"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="14.21" priority="3" width="3.53" spreadType="right" shape="238.98,69.57 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="1" speed="14.21" priority="3" width="3.53" spreadType="right" shape="0.00,0.00 238.98,69.57"/>
</edges>
