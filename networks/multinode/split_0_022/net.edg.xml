<!-- netgen synth split_0_022: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="179.59,-42.65 8.91,7.47"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="8.91,7.47 -3.04,10.98"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="-3.04,10.98 -173.73,61.10"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="-210.33,51.68 -8.91,-7.47"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="-8.91,-7.47 3.04,-10.98"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="16.06" priority="3" width="3.10" spreadType="center" shape="3.04,-10.98 204.47,-70.13"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="67.02,231.56 -3.04,10.98"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="-3.04,10.98 -8.91,-7.47"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="-8.91,-7.47 -78.97,-228.05"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="-68.98,-237.73 3.04,-10.98"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="3.04,-10.98 8.91,7.47"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="14.76" priority="2" width="3.10" spreadType="center" shape="8.91,7.47 80.93,234.23"/>
</edges>
