<!-- netgen synth split_0_022: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="13.45" priority="3" width="3.10" spreadType="center" shape="256.26,-65.70 12.07,6.01"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="13.45" priority="4" width="3.10" spreadType="center" shape="12.07,6.01 -6.51,11.47"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="13.45" priority="3" width="3.10" spreadType="center" shape="-6.51,11.47 -250.71,83.17"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="13.45" priority="3" width="3.10" spreadType="center" shape="-182.75,44.11 -12.07,-6.01"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="13.45" priority="4" width="3.10" spreadType="center" shape="-12.07,-6.01 6.51,-11.47"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="13.45" priority="3" width="3.10" spreadType="center" shape="6.51,-11.47 177.20,-61.59"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="14.06" priority="2" width="3.10" spreadType="center" shape="57.04,211.55 -6.51,11.47"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="14.06" priority="4" width="3.10" spreadType="center" shape="-6.51,11.47 -12.07,-6.01"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="14.06" priority="2" width="3.10" spreadType="center" shape="-12.07,-6.01 -75.62,-206.09"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="14.06" priority="2" width="3.10" spreadType="center" shape="-63.55,-232.04 6.51,-11.47"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="14.06" priority="4" width="3.10" spreadType="center" shape="6.51,-11.47 12.07,6.01"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="14.06" priority="2" width="3.10" spreadType="center" shape="12.07,6.01 82.13,226.59"/>
</edges>
