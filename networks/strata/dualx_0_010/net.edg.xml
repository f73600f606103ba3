<!-- netgen strata dualx_0_010: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="13.18" priority="3" width="3.18" spreadType="center" shape="4.98,-207.83 27.64,-18.29"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="2" speed="13.18" priority="4" width="3.18" spreadType="center" shape="27.64,-18.29 31.39,13.12"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="13.18" priority="3" width="3.18" spreadType="center" shape="31.39,13.12 54.06,202.67"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="13.18" priority="3" width="3.18" spreadType="center" shape="-4.85,208.92 -27.64,18.29"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="2" speed="13.18" priority="4" width="3.18" spreadType="center" shape="-27.64,18.29 -31.39,-13.12"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="13.18" priority="3" width="3.18" spreadType="center" shape="-31.39,-13.12 -54.19,-203.76"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.04" priority="2" width="3.18" spreadType="center" shape="272.49,-7.98 31.39,13.12"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="12.04" priority="4" width="3.18" spreadType="center" shape="31.39,13.12 -27.64,18.29"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.04" priority="2" width="3.18" spreadType="center" shape="-27.64,18.29 -268.73,39.38"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.04" priority="2" width="3.18" spreadType="center" shape="-262.52,7.11 -31.39,-13.12"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="12.04" priority="4" width="3.18" spreadType="center" shape="-31.39,-13.12 27.64,-18.29"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.04" priority="2" width="3.18" spreadType="center" shape="27.64,-18.29 258.77,-38.51"/>
</edges>
