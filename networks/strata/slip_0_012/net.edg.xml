<!-- netgen strata slip_0_012: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="14.94" priority="3" width="3.08" spreadType="right" shape="-97.48,-181.13 0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.94" priority="3" width="3.08" spreadType="right" shape="-0.00,0.00 -97.48,-181.13"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="1" speed="14.94" priority="2" width="3.08" spreadType="right" shape="218.92,-58.58 0.40,1.45"/>
    <edge id="A1_out" from="C" to="F" numLanes="1" speed="14.94" priority="2" width="3.08" spreadType="right" shape="-0.40,-1.45 22.73,-7.80"/>
    <edge id="A1_out1" from="F" to="A1o" numLanes="1" speed="14.94" priority="2" width="3.08" spreadType="right" shape="22.73,-7.80 218.13,-61.48"/>
    <edge id="A1_out2" from="F" to="A1f" numLanes="1" speed="14.94" priority="2" width="3.08" spreadType="right" shape="22.73,-7.80 153.72,-162.40"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="14.94" priority="3" width="3.08" spreadType="right" shape="114.18,217.96 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="14.94" priority="3" width="3.08" spreadType="right" shape="0.00,-0.00 114.18,217.96"/>
</edges>
