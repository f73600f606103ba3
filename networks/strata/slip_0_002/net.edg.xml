<!-- netgen strata slip_0_002: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="1" speed="13.58" priority="3" width="3.32" spreadType="right" shape="-103.24,169.48 -0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="13.58" priority="3" width="3.32" spreadType="right" shape="0.00,0.00 -103.24,169.48"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="13.58" priority="2" width="3.32" spreadType="right" shape="-134.11,-158.69 1.14,-0.98"/>
    <edge id="A1_out" from="C" to="F" numLanes="1" speed="13.58" priority="2" width="3.32" spreadType="right" shape="-1.14,0.98 -15.02,-15.21"/>
    <edge id="A1_out1" from="F" to="A1o" numLanes="1" speed="13.58" priority="2" width="3.32" spreadType="right" shape="-15.02,-15.21 -136.39,-156.74"/>
    <edge id="A1_out2" from="F" to="A1f" numLanes="1" speed="13.58" priority="2" width="3.32" spreadType="right" shape="-15.02,-15.21 -179.38,-103.23"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="13.58" priority="3" width="3.32" spreadType="right" shape="105.33,-152.25 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="13.58" priority="3" width="3.32" spreadType="right" shape="-0.00,-0.00 105.33,-152.25"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="13.58" priority="2" width="3.32" spreadType="right" shape="141.75,144.99 -0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="13.58" priority="2" width="3.32" spreadType="right" shape="0.00,-0.00 141.75,144.99"/>
</edges>
