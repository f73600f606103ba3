<!-- netgen synth split_0_005: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.43" priority="3" width="3.23" spreadType="center" shape="-64.24,-169.94 1.93,-12.23"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.43" priority="4" width="3.23" spreadType="center" shape="1.93,-12.23 8.40,3.20"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.43" priority="3" width="3.23" spreadType="center" shape="8.40,3.20 74.56,160.92"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.43" priority="3" width="3.23" spreadType="center" shape="79.23,205.68 -1.93,12.23"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.43" priority="4" width="3.23" spreadType="center" shape="-1.93,12.23 -8.40,-3.20"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.43" priority="3" width="3.23" spreadType="center" shape="-8.40,-3.20 -89.56,-196.66"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="11.05" priority="2" width="3.23" spreadType="center" shape="150.88,-121.38 8.40,3.20"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="11.05" priority="4" width="3.23" spreadType="center" shape="8.40,3.20 -1.93,12.23"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="11.05" priority="2" width="3.23" spreadType="center" shape="-1.93,12.23 -144.41,136.80"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="11.05" priority="2" width="3.23" spreadType="center" shape="-157.57,127.23 -8.40,-3.20"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="11.05" priority="4" width="3.23" spreadType="center" shape="-8.40,-3.20 1.93,-12.23"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="11.05" priority="2" width="3.23" spreadType="center" shape="1.93,-12.23 151.10,-142.65"/>
</edges>
