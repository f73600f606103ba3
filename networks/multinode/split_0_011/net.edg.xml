<!-- netgen synth split_0_011: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.40" priority="3" width="3.59" spreadType="center" shape="40.71,-199.88 13.88,-16.51"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.40" priority="4" width="3.59" spreadType="center" shape="13.88,-16.51 9.98,10.14"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.40" priority="3" width="3.59" spreadType="center" shape="9.98,10.14 -16.84,193.50"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.40" priority="3" width="3.59" spreadType="center" shape="-46.22,237.53 -13.88,16.51"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.40" priority="4" width="3.59" spreadType="center" shape="-13.88,16.51 -9.98,-10.14"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.40" priority="3" width="3.59" spreadType="center" shape="-9.98,-10.14 22.35,-231.16"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="14.62" priority="2" width="3.59" spreadType="center" shape="205.94,-42.18 9.98,10.14"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="14.62" priority="4" width="3.59" spreadType="center" shape="9.98,10.14 -13.88,16.51"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="14.62" priority="2" width="3.59" spreadType="center" shape="-13.88,16.51 -209.84,68.83"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="14.62" priority="2" width="3.59" spreadType="center" shape="-253.17,54.79 -9.98,-10.14"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="14.62" priority="4" width="3.59" spreadType="center" shape="-9.98,-10.14 13.88,-16.51"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="14.62" priority="2" width="3.59" spreadType="center" shape="13.88,-16.51 257.06,-81.44"/>
</edges>
