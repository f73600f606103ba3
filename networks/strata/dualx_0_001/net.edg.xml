<!-- netgen strata dualx_0_001: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="14.02" priority="3" width="3.15" spreadType="center" shape="-142.10,-140.53 2.71,-22.88"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="2" speed="14.02" priority="4" width="3.15" spreadType="center" shape="2.71,-22.88 32.57,1.38"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="14.02" priority="3" width="3.15" spreadType="center" shape="32.57,1.38 177.38,119.03"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="14.02" priority="3" width="3.15" spreadType="center" shape="138.02,137.21 -2.71,22.88"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="2" speed="14.02" priority="4" width="3.15" spreadType="center" shape="-2.71,22.88 -32.57,-1.38"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="14.02" priority="3" width="3.15" spreadType="center" shape="-32.57,-1.38 -173.30,-115.71"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="13.73" priority="2" width="3.15" spreadType="center" shape="212.25,-108.12 32.57,1.38"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="2" speed="13.73" priority="4" width="3.15" spreadType="center" shape="32.57,1.38 -2.71,22.88"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="13.73" priority="2" width="3.15" spreadType="center" shape="-2.71,22.88 -182.39,132.38"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="13.73" priority="2" width="3.15" spreadType="center" shape="-239.87,124.95 -32.57,-1.38"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="2" speed="13.73" priority="4" width="3.15" spreadType="center" shape="-32.57,-1.38 2.71,-22.88"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="13.73" priority="2" width="3.15" spreadType="center" shape="2.71,-22.88 210.01,-149.21"/>
</edges>
