<!-- netgen synth split_0_021: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.06" priority="3" width="3.25" spreadType="center" shape="58.30,-211.00 10.66,-8.15"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.06" priority="4" width="3.25" spreadType="center" shape="10.66,-8.15 4.37,18.67"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.06" priority="3" width="3.25" spreadType="center" shape="4.37,18.67 -43.27,221.52"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.06" priority="3" width="3.25" spreadType="center" shape="-68.76,255.54 -10.66,8.15"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.06" priority="4" width="3.25" spreadType="center" shape="-10.66,8.15 -4.37,-18.67"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.06" priority="3" width="3.25" spreadType="center" shape="-4.37,-18.67 53.72,-266.06"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="13.32" priority="2" width="3.25" spreadType="center" shape="192.68,150.43 4.37,18.67"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="13.32" priority="4" width="3.25" spreadType="center" shape="4.37,18.67 -10.66,8.15"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="13.32" priority="2" width="3.25" spreadType="center" shape="-10.66,8.15 -198.97,-123.61"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="13.32" priority="2" width="3.25" spreadType="center" shape="-207.09,-160.51 -4.37,-18.67"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="13.32" priority="4" width="3.25" spreadType="center" shape="-4.37,-18.67 10.66,-8.15"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="13.32" priority="2" width="3.25" spreadType="center" shape="10.66,-8.15 213.38,133.69"/>
</edges>
