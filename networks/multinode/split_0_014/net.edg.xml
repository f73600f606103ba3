<!-- netgen synth split_0_014: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="14.27" priority="3" width="3.32" spreadType="center" shape="-237.79,-25.12 -9.34,-11.64"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="14.27" priority="4" width="3.32" spreadType="center" shape="-9.34,-11.64 3.48,-10.89"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="14.27" priority="3" width="3.32" spreadType="center" shape="3.48,-10.89 231.93,2.59"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="14.27" priority="3" width="3.32" spreadType="center" shape="191.01,22.36 9.34,11.64"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="14.27" priority="4" width="3.32" spreadType="center" shape="9.34,11.64 -3.48,10.89"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="14.27" priority="3" width="3.32" spreadType="center" shape="-3.48,10.89 -185.14,0.17"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.39" priority="2" width="3.32" spreadType="center" shape="-54.10,-232.02 3.48,-10.89"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="12.39" priority="4" width="3.32" spreadType="center" shape="3.48,-10.89 9.34,11.64"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.39" priority="2" width="3.32" spreadType="center" shape="9.34,11.64 66.91,232.78"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.39" priority="2" width="3.32" spreadType="center" shape="51.18,220.83 -3.48,10.89"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="12.39" priority="4" width="3.32" spreadType="center" shape="-3.48,10.89 -9.34,-11.64"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.39" priority="2" width="3.32" spreadType="center" shape="-9.34,-11.64 -64.00,-221.59"/>
</edges>
