<!-- netgen synth split_0_015: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="-1.28,-204.92 8.15,-17.41"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="8.15,-17.41 9.55,10.26"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="9.55,10.26 18.98,197.78"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="2.15,222.19 -8.15,17.41"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="-8.15,17.41 -9.55,-10.26"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="14.76" priority="3" width="3.14" spreadType="center" shape="-9.55,-10.26 -19.85,-215.04"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="237.46,-81.78 9.55,10.26"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="9.55,10.26 -8.15,17.41"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="-8.15,17.41 -236.07,109.46"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="-231.66,79.44 -9.55,-10.26"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="-9.55,-10.26 8.15,-17.41"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="11.40" priority="2" width="3.14" spreadType="center" shape="8.15,-17.41 230.27,-107.12"/>
</edges>
