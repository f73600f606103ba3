<!-- netgen strata dualx_0_003: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="1" speed="15.18" priority="3" width="3.21" spreadType="center" shape="176.53,-164.07 25.29,14.37"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="1" speed="15.18" priority="3" width="3.21" spreadType="center" shape="25.29,14.37 -125.95,192.81"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="1" speed="15.18" priority="3" width="3.21" spreadType="center" shape="-151.34,134.35 -25.29,-14.37"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="1" speed="15.18" priority="3" width="3.21" spreadType="center" shape="-25.29,-14.37 100.76,-163.08"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="2" speed="14.48" priority="2" width="3.21" spreadType="right" shape="236.99,134.64 25.29,14.37"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="2" speed="14.48" priority="2" width="3.21" spreadType="right" shape="25.29,14.37 236.99,134.64"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="2" speed="14.48" priority="4" width="3.21" spreadType="right" shape="25.29,14.37 -25.29,-14.37"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="2" speed="14.48" priority="4" width="3.21" spreadType="right" shape="-25.29,-14.37 25.29,14.37"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="2" speed="14.48" priority="2" width="3.21" spreadType="right" shape="-249.30,-141.63 -25.29,-14.37"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="2" speed="14.48" priority="2" width="3.21" spreadType="right" shape="-25.29,-14.37 -249.30,-141.63"/>
</edges>
