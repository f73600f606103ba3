<!-- netgen strata slip_0_010: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="13.96" priority="3" width="3.03" spreadType="right" shape="-197.14,-149.65 0.90,-1.20"/>
    <edge id="A0_out" from="C" to="F" numLanes="1" speed="13.96" priority="3" width="3.03" spreadType="right" shape="-0.90,1.20 -18.96,-12.34"/>
    <edge id="A0_out1" from="F" to="A0o" numLanes="1" speed="13.96" priority="3" width="3.03" spreadType="right" shape="-18.96,-12.34 -198.94,-147.24"/>
    <edge id="A0_out2" from="F" to="A0f" numLanes="1" speed="13.96" priority="3" width="3.03" spreadType="right" shape="-18.96,-12.34 -242.76,-34.83"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="13.96" priority="2" width="3.03" spreadType="right" shape="100.58,-181.81 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="13.96" priority="2" width="3.03" spreadType="right" shape="-0.00,-0.00 100.58,-181.81"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="13.96" priority="3" width="3.03" spreadType="right" shape="202.91,92.52 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="13.96" priority="3" width="3.03" spreadType="right" shape="0.00,-0.00 202.91,92.52"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="13.96" priority="2" width="3.03" spreadType="right" shape="-90.94,166.25 -0.00,-0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="13.96" priority="2" width="3.03" spreadType="right" shape="0.00,0.00 -90.94,166.25"/>
</edges>
