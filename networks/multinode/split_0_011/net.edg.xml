<!-- netgen synth split_0_011: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="47.35,-238.17 15.01,-17.15"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="15.01,-17.15 11.01,10.20"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="11.01,10.20 -21.32,231.22"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="-44.37,217.83 -15.01,17.15"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="-15.01,17.15 -11.01,-10.20"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="16.62" priority="3" width="3.59" spreadType="center" shape="-11.01,-10.20 18.35,-210.88"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="254.19,-54.73 11.01,10.20"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="11.01,10.20 -15.01,17.15"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="-15.01,17.15 -258.19,82.08"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="-206.66,42.04 -11.01,-10.20"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="-11.01,-10.20 15.01,-17.15"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="11.68" priority="2" width="3.59" spreadType="center" shape="15.01,-17.15 210.66,-69.39"/>
</edges>
