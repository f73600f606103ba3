<!-- netgen strata slip_0_007: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="13.83" priority="3" width="3.17" spreadType="right" shape="-111.20,173.62 -1.27,-0.80"/>
    <edge id="A0_out" from="C" to="F" numLanes="1" speed="13.83" priority="3" width="3.17" spreadType="right" shape="1.27,0.80 -9.82,18.39"/>
    <edge id="A0_out1" from="F" to="A0o" numLanes="1" speed="13.83" priority="3" width="3.17" spreadType="right" shape="-9.82,18.39 -108.66,175.22"/>
    <edge id="A0_out2" from="F" to="A0f" numLanes="1" speed="13.83" priority="3" width="3.17" spreadType="right" shape="-9.82,18.39 -48.94,199.59"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="13.83" priority="2" width="3.17" spreadType="right" shape="-168.65,-92.21 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="13.83" priority="2" width="3.17" spreadType="right" shape="-0.00,0.00 -168.65,-92.21"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="13.83" priority="3" width="3.17" spreadType="right" shape="110.60,-207.36 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="13.83" priority="3" width="3.17" spreadType="right" shape="-0.00,-0.00 110.60,-207.36"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="13.83" priority="2" width="3.17" spreadType="right" shape="148.52,102.36 -0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="13.83" priority="2" width="3.17" spreadType="right" shape="0.00,-0.00 148.52,102.36"/>
</edges>
