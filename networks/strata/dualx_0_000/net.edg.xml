<!-- netgen strata dualx_0_000: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="13.78" priority="3" width="3.15" spreadType="center" shape="-91.43,-184.52 10.96,-29.62"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="2" speed="13.78" priority="4" width="3.15" spreadType="center" shape="10.96,-29.62 30.01,-0.80"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="13.78" priority="3" width="3.15" spreadType="center" shape="30.01,-0.80 132.41,154.10"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="13.78" priority="3" width="3.15" spreadType="center" shape="91.62,184.79 -10.96,29.62"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="2" speed="13.78" priority="4" width="3.15" spreadType="center" shape="-10.96,29.62 -30.01,0.80"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="13.78" priority="3" width="3.15" spreadType="center" shape="-30.01,0.80 -132.59,-154.38"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="13.28" priority="2" width="3.15" spreadType="center" shape="216.67,-139.35 30.01,-0.80"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="13.28" priority="4" width="3.15" spreadType="center" shape="30.01,-0.80 -10.96,29.62"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="13.28" priority="2" width="3.15" spreadType="center" shape="-10.96,29.62 -197.62,168.17"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="13.28" priority="2" width="3.15" spreadType="center" shape="-207.91,132.85 -30.01,0.80"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="13.28" priority="4" width="3.15" spreadType="center" shape="-30.01,0.80 10.96,-29.62"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="13.28" priority="2" width="3.15" spreadType="center" shape="10.96,-29.62 188.86,-161.67"/>
</edges>
