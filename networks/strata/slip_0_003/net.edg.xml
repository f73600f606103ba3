<!-- netgen strata slip_0_003: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0i" to="D" numLanes="2" speed="13.88" priority="3" width="3.25" spreadType="right" shape="-33.36,176.89 -13.16,62.81"/>
    <edge id="A0_in2" from="D" to="C" numLanes="2" speed="13.88" priority="3" width="3.25" spreadType="right" shape="-13.16,62.81 -1.97,-0.35"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="13.88" priority="3" width="3.25" spreadType="right" shape="1.97,0.35 -29.42,177.59"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="13.88" priority="2" width="3.25" spreadType="right" shape="-183.06,-37.84 0.29,-1.47"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="13.88" priority="2" width="3.25" spreadType="right" shape="-0.29,1.47 -183.64,-34.90"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="13.88" priority="3" width="3.25" spreadType="right" shape="38.06,-229.40 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="13.88" priority="3" width="3.25" spreadType="right" shape="-0.00,-0.00 38.06,-229.40"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="9.71" priority="1" width="3.25" spreadType="center" shape="-13.15,62.81 -20.10,55.48 -18.92,48.50 -17.85,41.63 -16.92,35.03 -16.13,28.84 -15.50,23.19 -15.05,18.23 -14.79,14.10 -14.74,10.95 -14.90,8.91 -15.30,8.13"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="9.71" priority="1" width="3.25" spreadType="center" shape="-15.30,8.13 -185.48,-25.63"/>
</edges>
