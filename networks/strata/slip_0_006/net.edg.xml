<!-- netgen strata slip_0_006: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="15.95" priority="3" width="3.54" spreadType="right" shape="-194.69,5.73 -0.06,-1.50"/>
    <edge id="A0_out" from="C" to="F" numLanes="1" speed="15.95" priority="3" width="3.54" spreadType="right" shape="0.06,1.50 -21.23,2.29"/>
    <edge id="A0_out1" from="F" to="A0o" numLanes="1" speed="15.95" priority="3" width="3.54" spreadType="right" shape="-21.23,2.29 -194.58,8.73"/>
    <edge id="A0_out2" from="F" to="A0f" numLanes="1" speed="15.95" priority="3" width="3.54" spreadType="right" shape="-21.23,2.29 -160.54,105.66"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="15.95" priority="2" width="3.54" spreadType="right" shape="-69.26,-156.34 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="15.95" priority="2" width="3.54" spreadType="right" shape="-0.00,0.00 -69.26,-156.34"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="15.95" priority="3" width="3.54" spreadType="right" shape="213.93,-22.93 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="15.95" priority="3" width="3.54" spreadType="right" shape="-0.00,-0.00 213.93,-22.93"/>
</edges>
