<!-- netgen synth split_0_014: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="-192.97,-17.50 -11.30,-6.78"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="-11.30,-6.78 8.06,-5.64"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="8.06,-5.64 189.73,5.07"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="239.41,20.24 11.30,6.78"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="11.30,6.78 -8.06,5.64"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="14.39" priority="3" width="3.32" spreadType="center" shape="-8.06,5.64 -236.17,-7.81"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="-46.60,-215.58 8.06,-5.64"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="8.06,-5.64 11.30,6.78"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="11.30,6.78 65.95,216.73"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="38.09,182.91 -8.06,5.64"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="-8.06,5.64 -11.30,-6.78"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="13.62" priority="2" width="3.32" spreadType="center" shape="-11.30,-6.78 -57.45,-184.06"/>
</edges>
