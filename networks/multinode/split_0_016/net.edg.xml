<!-- netgen synth split_0_016: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="249.61,-23.78 15.03,7.01"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="15.03,7.01 -6.66,9.86"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="-6.66,9.86 -241.24,40.65"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="-204.86,17.91 -15.03,-7.01"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="-15.03,-7.01 6.66,-9.86"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="14.65" priority="3" width="3.49" spreadType="center" shape="6.66,-9.86 196.49,-34.78"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="96.88,218.56 -6.66,9.86"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="-6.66,9.86 -15.03,-7.01"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="-15.03,-7.01 -118.57,-215.71"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="-76.53,-177.55 6.66,-9.86"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="6.66,-9.86 15.03,7.01"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="13.81" priority="2" width="3.49" spreadType="center" shape="15.03,7.01 98.22,174.70"/>
</edges>
