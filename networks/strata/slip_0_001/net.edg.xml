<!-- netgen strata slip_0_001: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="13.21" priority="3" width="3.16" spreadType="right" shape="178.79,-169.47 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="13.21" priority="3" width="3.16" spreadType="right" shape="-0.00,-0.00 178.79,-169.47"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="13.21" priority="2" width="3.16" spreadType="right" shape="125.62,171.70 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="13.21" priority="2" width="3.16" spreadType="right" shape="0.00,-0.00 125.62,171.70"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="2" speed="13.21" priority="3" width="3.16" spreadType="right" shape="-137.76,138.15 -1.07,-1.05"/>
    <edge id="A2_out" from="C" to="F" numLanes="1" speed="13.21" priority="3" width="3.16" spreadType="right" shape="1.07,1.05 -13.54,15.93"/>
    <edge id="A2_out1" from="F" to="A2o" numLanes="1" speed="13.21" priority="3" width="3.16" spreadType="right" shape="-13.54,15.93 -135.62,140.25"/>
    <edge id="A2_out2" from="F" to="A2f" numLanes="1" speed="13.21" priority="3" width="3.16" spreadType="right" shape="-13.54,15.93 -85.49,174.62"/>
</edges>
