<!-- netgen strata slip_0_013: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="12.79" priority="3" width="3.23" spreadType="right" shape="-240.88,65.15 -0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="12.79" priority="3" width="3.23" spreadType="right" shape="0.00,0.00 -240.88,65.15"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="-23.03,-177.38 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="-0.00,0.00 -23.03,-177.38"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="12.79" priority="3" width="3.23" spreadType="right" shape="259.40,-7.79 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="12.79" priority="3" width="3.23" spreadType="right" shape="-0.00,-0.00 259.40,-7.79"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="54.97,185.78 -1.44,0.44"/>
    <edge id="A3_out" from="C" to="F" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="1.44,-0.44 8.41,22.50"/>
    <edge id="A3_out1" from="F" to="A3o" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="8.41,22.50 57.84,184.91"/>
    <edge id="A3_out2" from="F" to="A3f" numLanes="1" speed="12.79" priority="2" width="3.23" spreadType="right" shape="8.41,22.50 131.92,138.98"/>
</edges>
