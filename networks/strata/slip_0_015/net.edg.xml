<!-- netgen strata slip_0_015: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="1" speed="14.76" priority="3" width="3.34" spreadType="right" shape="-110.06,216.09 -1.34,-0.67"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="1" speed="14.76" priority="3" width="3.34" spreadType="right" shape="1.34,0.67 -107.38,217.44"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="14.76" priority="2" width="3.34" spreadType="right" shape="-238.13,-103.73 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="14.76" priority="2" width="3.34" spreadType="right" shape="-0.00,0.00 -238.13,-103.73"/>
    <edge id="A2_in" from="A2" to="C" numLanes="1" speed="14.76" priority="3" width="3.34" spreadType="right" shape="113.45,-130.73 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="14.76" priority="3" width="3.34" spreadType="right" shape="-0.00,-0.00 113.45,-130.73"/>
    <edge id="A3_in" from="A3i" to="D" numLanes="1" speed="14.76" priority="2" width="3.34" spreadType="right" shape="172.18,149.19 45.23,41.13"/>
    <edge id="A3_in2" from="D" to="C" numLanes="1" speed="14.76" priority="2" width="3.34" spreadType="right" shape="45.23,41.13 -1.30,1.52"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="1" speed="14.76" priority="2" width="3.34" spreadType="right" shape="1.30,-1.52 174.77,146.15"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="10.33" priority="1" width="3.34" spreadType="center" shape="45.23,41.13 37.41,41.06 32.37,36.79 27.43,32.63 22.67,28.67 18.21,24.99 14.14,21.66 10.56,18.78 7.59,16.43 5.32,14.69 3.86,13.64 3.30,13.36"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="10.33" priority="1" width="3.34" spreadType="center" shape="3.30,13.36 -100.73,220.77"/>
</edges>
