<!-- netgen strata dualx_0_011: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="3" speed="14.15" priority="3" width="3.35" spreadType="center" shape="251.43,-24.96 9.69,22.14"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="3" speed="14.15" priority="3" width="3.35" spreadType="center" shape="9.69,22.14 -232.05,69.25"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="3" speed="14.15" priority="3" width="3.35" spreadType="center" shape="-245.82,23.87 -9.69,-22.14"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="3" speed="14.15" priority="3" width="3.35" spreadType="center" shape="-9.69,-22.14 226.44,-68.16"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="1" speed="12.28" priority="2" width="3.35" spreadType="right" shape="78.32,178.94 9.69,22.14"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="1" speed="12.28" priority="2" width="3.35" spreadType="right" shape="9.69,22.14 78.32,178.94"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="1" speed="12.28" priority="4" width="3.35" spreadType="right" shape="9.69,22.14 -9.69,-22.14"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="1" speed="12.28" priority="4" width="3.35" spreadType="right" shape="-9.69,-22.14 9.69,22.14"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="1" speed="12.28" priority="2" width="3.35" spreadType="right" shape="-86.59,-197.86 -9.69,-22.14"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="1" speed="12.28" priority="2" width="3.35" spreadType="right" shape="-9.69,-22.14 -86.59,-197.86"/>
</edges>
