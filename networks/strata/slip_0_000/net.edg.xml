<!-- netgen strata slip_0_000: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="1" speed="15.64" priority="3" width="3.54" spreadType="right" shape="-212.87,-147.92 0.85,-1.24"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="1" speed="15.64" priority="3" width="3.54" spreadType="right" shape="-0.85,1.24 -214.57,-145.44"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="15.64" priority="2" width="3.54" spreadType="right" shape="88.76,-179.81 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="15.64" priority="2" width="3.54" spreadType="right" shape="-0.00,-0.00 88.76,-179.81"/>
    <edge id="A2_in" from="A2i" to="D" numLanes="1" speed="15.64" priority="3" width="3.54" spreadType="right" shape="128.46,140.36 36.84,42.34"/>
    <edge id="A2_in2" from="D" to="C" numLanes="1" speed="15.64" priority="3" width="3.54" spreadType="right" shape="36.84,42.34 -1.46,1.37"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="1" speed="15.64" priority="3" width="3.54" spreadType="right" shape="1.46,-1.37 131.39,137.63"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="10.95" priority="1" width="3.54" spreadType="center" shape="36.83,42.33 28.86,41.58 24.47,36.96 19.78,32.17 14.93,27.34 10.05,22.57 5.24,17.99 0.65,13.71 -3.61,9.86 -7.40,6.56 -10.60,3.91 -13.09,2.05"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="10.95" priority="1" width="3.54" spreadType="center" shape="-13.09,2.05 -218.87,-139.18"/>
</edges>
