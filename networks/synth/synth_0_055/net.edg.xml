<!-- netgen synth synth_0_055: layout cross, control right_before_left -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="16.42" priority="3" width="3.12" spreadType="right" shape="239.01,98.46 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="16.42" priority="3" width="3.12" spreadType="right" shape="0.00,0.00 239.01,98.46"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="8.64" priority="1" width="3.08" spreadType="right" shape="-68.68,237.78 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="8.64" priority="1" width="3.08" spreadType="right" shape="-0.00,0.00 -68.68,237.78"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="14.61" priority="3" width="3.14" spreadType="center" shape="-225.13,-23.90 0.00,-0.00"/>
    <edge id="A3_in" from="A3" to="C" numLanes="4" speed="9.90" priority="1" width="3.46" spreadType="right" shape="-28.71,-255.59 0.00,-0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="9.90" priority="1" width="3.46" spreadType="right" shape="0.00,-0.00 -28.71,-255.59"/>
</edges>
