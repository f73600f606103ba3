<!-- netgen synth split_0_015: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.97" priority="3" width="3.14" spreadType="center" shape="-3.84,-190.54 5.15,-11.81"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.97" priority="4" width="3.14" spreadType="center" shape="5.15,-11.81 6.11,7.26"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.97" priority="3" width="3.14" spreadType="center" shape="6.11,7.26 15.10,185.99"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.97" priority="3" width="3.14" spreadType="center" shape="4.28,199.32 -5.15,11.81"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.97" priority="4" width="3.14" spreadType="center" shape="-5.15,11.81 -6.11,-7.26"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.97" priority="3" width="3.14" spreadType="center" shape="-6.11,-7.26 -15.54,-194.77"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="12.76" priority="2" width="3.14" spreadType="center" shape="196.23,-69.52 6.11,7.26"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="12.76" priority="4" width="3.14" spreadType="center" shape="6.11,7.26 -5.15,11.81"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="12.76" priority="2" width="3.14" spreadType="center" shape="-5.15,11.81 -195.27,88.59"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="12.76" priority="2" width="3.14" spreadType="center" shape="-234.03,84.79 -6.11,-7.26"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="12.76" priority="4" width="3.14" spreadType="center" shape="-6.11,-7.26 5.15,-11.81"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="12.76" priority="2" width="3.14" spreadType="center" shape="5.15,-11.81 233.07,-103.85"/>
</edges>
