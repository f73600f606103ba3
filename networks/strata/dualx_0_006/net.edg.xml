<!-- netgen strata dualx_0_006: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="3" speed="14.62" priority="3" width="3.36" spreadType="center" shape="105.88,-202.78 31.85,-16.11"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="3" speed="14.62" priority="4" width="3.36" spreadType="center" shape="31.85,-16.11 12.26,33.29"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="3" speed="14.62" priority="3" width="3.36" spreadType="center" shape="12.26,33.29 -61.77,219.96"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="3" speed="14.62" priority="3" width="3.36" spreadType="center" shape="-121.13,241.25 -31.85,16.11"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="3" speed="14.62" priority="4" width="3.36" spreadType="center" shape="-31.85,16.11 -12.26,-33.29"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="3" speed="14.62" priority="3" width="3.36" spreadType="center" shape="-12.26,-33.29 77.03,-258.43"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="13.65" priority="2" width="3.36" spreadType="center" shape="248.18,125.19 12.26,33.29"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="2" speed="13.65" priority="4" width="3.36" spreadType="center" shape="12.26,33.29 -31.85,16.11"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="13.65" priority="2" width="3.36" spreadType="center" shape="-31.85,16.11 -267.77,-75.80"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="13.65" priority="2" width="3.36" spreadType="center" shape="-246.18,-124.41 -12.26,-33.29"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="2" speed="13.65" priority="4" width="3.36" spreadType="center" shape="-12.26,-33.29 31.85,-16.11"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="13.65" priority="2" width="3.36" spreadType="center" shape="31.85,-16.11 265.77,75.02"/>
</edges>
