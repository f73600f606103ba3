<!-- netgen strata dualx_0_004: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="13.51" priority="3" width="3.27" spreadType="center" shape="155.84,-149.36 30.48,5.50"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="1" speed="13.51" priority="4" width="3.27" spreadType="center" shape="30.48,5.50 -0.45,43.71"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="13.51" priority="3" width="3.27" spreadType="center" shape="-0.45,43.71 -125.81,198.57"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="13.51" priority="3" width="3.27" spreadType="center" shape="-174.78,172.76 -30.48,-5.50"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="1" speed="13.51" priority="4" width="3.27" spreadType="center" shape="-30.48,-5.50 0.45,-43.71"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="13.51" priority="3" width="3.27" spreadType="center" shape="0.45,-43.71 144.75,-221.97"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.12" priority="2" width="3.27" spreadType="center" shape="119.48,240.27 -0.45,43.71"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="12.12" priority="4" width="3.27" spreadType="center" shape="-0.45,43.71 -30.48,-5.50"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.12" priority="2" width="3.27" spreadType="center" shape="-30.48,-5.50 -150.41,-202.07"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.12" priority="2" width="3.27" spreadType="center" shape="-123.80,-247.34 0.45,-43.71"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="12.12" priority="4" width="3.27" spreadType="center" shape="0.45,-43.71 30.48,5.50"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.12" priority="2" width="3.27" spreadType="center" shape="30.48,5.50 154.73,209.14"/>
</edges>
