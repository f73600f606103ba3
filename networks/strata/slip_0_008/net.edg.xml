<!-- netgen strata slip_0_008: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="14.55" priority="3" width="3.57" spreadType="right" shape="167.55,37.64 -0.32,1.47"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="14.55" priority="3" width="3.57" spreadType="right" shape="0.32,-1.47 168.18,34.71"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="14.55" priority="2" width="3.57" spreadType="right" shape="-36.55,230.63 -0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="14.55" priority="2" width="3.57" spreadType="right" shape="0.00,0.00 -36.55,230.63"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="14.55" priority="3" width="3.57" spreadType="right" shape="-247.46,-45.12 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="14.55" priority="3" width="3.57" spreadType="right" shape="-0.00,0.00 -247.46,-45.12"/>
    <edge id="A3_in" from="A3i" to="D" numLanes="1" speed="14.55" priority="2" width="3.57" spreadType="right" shape="92.13,-240.46 20.62,-49.38"/>
    <edge id="A3_in2" from="D" to="C" numLanes="1" speed="14.55" priority="2" width="3.57" spreadType="right" shape="20.62,-49.38 1.87,0.70"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="1" speed="14.55" priority="2" width="3.57" spreadType="right" shape="-1.87,-0.70 88.38,-241.87"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="10.19" priority="1" width="3.57" spreadType="center" shape="20.61,-49.38 23.53,-41.88 21.85,-37.16 20.35,-32.50 19.06,-28.00 18.00,-23.76 17.17,-19.87 16.61,-16.44 16.32,-13.56 16.33,-11.33 16.66,-9.85 17.32,-9.22"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="10.19" priority="1" width="3.57" spreadType="center" shape="17.32,-9.22 170.54,23.80"/>
</edges>
