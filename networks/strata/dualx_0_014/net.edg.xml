<!-- netgen strata dualx_0_014: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.02" priority="3" width="3.05" spreadType="center" shape="65.21,-248.94 22.18,-6.61"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="1" speed="16.02" priority="4" width="3.05" spreadType="center" shape="22.18,-6.61 16.51,25.32"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.02" priority="3" width="3.05" spreadType="center" shape="16.51,25.32 -26.52,267.65"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.02" priority="3" width="3.05" spreadType="center" shape="-63.90,241.60 -22.18,6.61"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="1" speed="16.02" priority="4" width="3.05" spreadType="center" shape="-22.18,6.61 -16.51,-25.32"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.02" priority="3" width="3.05" spreadType="center" shape="-16.51,-25.32 25.22,-260.31"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="11.37" priority="2" width="3.05" spreadType="center" shape="210.80,119.27 16.51,25.32"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="11.37" priority="4" width="3.05" spreadType="center" shape="16.51,25.32 -22.18,6.61"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="11.37" priority="2" width="3.05" spreadType="center" shape="-22.18,6.61 -216.47,-87.34"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="11.37" priority="2" width="3.05" spreadType="center" shape="-214.09,-120.86 -16.51,-25.32"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="11.37" priority="4" width="3.05" spreadType="center" shape="-16.51,-25.32 22.18,-6.61"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="11.37" priority="2" width="3.05" spreadType="center" shape="22.18,-6.61 219.76,88.93"/>
</edges>
