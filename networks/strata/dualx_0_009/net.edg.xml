<!-- netgen strata dualx_0_009: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="1" speed="14.58" priority="3" width="3.06" spreadType="center" shape="-110.94,-179.67 19.68,-13.37"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="1" speed="14.58" priority="3" width="3.06" spreadType="center" shape="19.68,-13.37 150.31,152.92"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="1" speed="14.58" priority="3" width="3.06" spreadType="center" shape="140.78,217.66 -19.68,13.37"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="1" speed="14.58" priority="3" width="3.06" spreadType="center" shape="-19.68,13.37 -180.15,-190.91"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="2" speed="12.58" priority="2" width="3.06" spreadType="right" shape="207.51,-140.98 19.68,-13.37"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="2" speed="12.58" priority="2" width="3.06" spreadType="right" shape="19.68,-13.37 207.51,-140.98"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="2" speed="12.58" priority="4" width="3.06" spreadType="right" shape="19.68,-13.37 -19.68,13.37"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="2" speed="12.58" priority="4" width="3.06" spreadType="right" shape="-19.68,13.37 19.68,-13.37"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="2" speed="12.58" priority="2" width="3.06" spreadType="right" shape="-168.83,114.70 -19.68,13.37"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="2" speed="12.58" priority="2" width="3.06" spreadType="right" shape="-19.68,13.37 -168.83,114.70"/>
</edges>
