<!-- netgen strata slip_0_004: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="12.53" priority="3" width="3.14" spreadType="right" shape="95.55,177.13 -1.31,0.72"/>
    <edge id="A0_out" from="C" to="F" numLanes="1" speed="12.53" priority="3" width="3.14" spreadType="right" shape="1.31,-0.72 10.96,16.85"/>
    <edge id="A0_out1" from="F" to="A0o" numLanes="1" speed="12.53" priority="3" width="3.14" spreadType="right" shape="10.96,16.85 98.18,175.69"/>
    <edge id="A0_out2" from="F" to="A0f" numLanes="1" speed="12.53" priority="3" width="3.14" spreadType="right" shape="10.96,16.85 167.64,107.88"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="12.53" priority="2" width="3.14" spreadType="right" shape="-154.49,86.17 -0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="12.53" priority="2" width="3.14" spreadType="right" shape="0.00,0.00 -154.49,86.17"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="12.53" priority="3" width="3.14" spreadType="right" shape="-99.91,-211.54 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="12.53" priority="3" width="3.14" spreadType="right" shape="-0.00,0.00 -99.91,-211.54"/>
    <edge id="A3_in" from="A3" to="C" numLanes="1" speed="12.53" priority="2" width="3.14" spreadType="right" shape="202.69,-132.48 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="1" speed="12.53" priority="2" width="3.14" spreadType="right" shape="-0.00,-0.00 202.69,-132.48"/>
</edges>
