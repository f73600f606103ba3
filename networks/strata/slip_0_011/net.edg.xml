<!-- netgen strata slip_0_011: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="15.14" priority="3" width="3.35" spreadType="right" shape="100.84,-166.62 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="15.14" priority="3" width="3.35" spreadType="right" shape="-0.00,-0.00 100.84,-166.62"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="15.14" priority="2" width="3.35" spreadType="right" shape="226.41,103.26 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="15.14" priority="2" width="3.35" spreadType="right" shape="0.00,-0.00 226.41,103.26"/>
    <edge id="A2_in" from="A2i" to="D" numLanes="2" speed="15.14" priority="3" width="3.35" spreadType="right" shape="-102.87,225.87 -24.85,50.83"/>
    <edge id="A2_in2" from="D" to="C" numLanes="2" speed="15.14" priority="3" width="3.35" spreadType="right" shape="-24.85,50.83 -1.83,-0.81"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="2" speed="15.14" priority="3" width="3.35" spreadType="right" shape="1.83,0.81 -99.21,227.49"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="1" speed="15.14" priority="2" width="3.35" spreadType="right" shape="-178.64,-71.04 0.54,-1.40"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="1" speed="15.14" priority="2" width="3.35" spreadType="right" shape="-0.54,1.40 -179.73,-68.24"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="10.60" priority="1" width="3.35" spreadType="center" shape="-24.85,50.83 -30.05,41.94 -27.58,36.27 -25.24,30.67 -23.09,25.28 -21.15,20.19 -19.47,15.54 -18.10,11.44 -17.06,8.00 -16.41,5.35 -16.18,3.59 -16.42,2.86"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="10.60" priority="1" width="3.35" spreadType="center" shape="-16.42,2.86 -182.31,-61.61"/>
</edges>
