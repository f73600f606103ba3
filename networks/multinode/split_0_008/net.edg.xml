<!-- netgen synth split_0_008: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="-76.63,-219.83 2.98,-13.45"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="2.98,-13.45 10.98,7.30"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="10.98,7.30 90.59,213.67"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="62.11,182.20 -2.98,13.45"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="-2.98,13.45 -10.98,-7.30"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="15.87" priority="3" width="3.27" spreadType="center" shape="-10.98,-7.30 -76.07,-176.04"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="177.60,-66.13 10.98,7.30"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="10.98,7.30 -2.98,13.45"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="-2.98,13.45 -169.59,86.88"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="-189.99,71.59 -10.98,-7.30"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="-10.98,-7.30 2.98,-13.45"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="14.45" priority="2" width="3.27" spreadType="center" shape="2.98,-13.45 181.99,-92.34"/>
</edges>
