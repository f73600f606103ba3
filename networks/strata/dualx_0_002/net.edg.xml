<!-- netgen strata dualx_0_002: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="15.95" priority="3" width="3.09" spreadType="center" shape="230.44,-49.56 25.28,17.95"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="1" speed="15.95" priority="4" width="3.09" spreadType="center" shape="25.28,17.95 -26.17,34.88"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="15.95" priority="3" width="3.09" spreadType="center" shape="-26.17,34.88 -231.34,102.38"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="15.95" priority="3" width="3.09" spreadType="center" shape="-203.05,40.55 -25.28,-17.95"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="1" speed="15.95" priority="4" width="3.09" spreadType="center" shape="-25.28,-17.95 26.17,-34.88"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="15.95" priority="3" width="3.09" spreadType="center" shape="26.17,-34.88 203.95,-93.37"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="14.60" priority="2" width="3.09" spreadType="center" shape="-29.86,251.75 -26.17,34.88"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="14.60" priority="4" width="3.09" spreadType="center" shape="-26.17,34.88 -25.28,-17.95"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="14.60" priority="2" width="3.09" spreadType="center" shape="-25.28,-17.95 -21.59,-234.83"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="14.60" priority="2" width="3.09" spreadType="center" shape="29.11,-207.96 26.17,-34.88"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="14.60" priority="4" width="3.09" spreadType="center" shape="26.17,-34.88 25.28,17.95"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="14.60" priority="2" width="3.09" spreadType="center" shape="25.28,17.95 22.34,191.03"/>
</edges>
