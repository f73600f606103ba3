<!-- netgen synth split_0_006: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="182.98,-15.42 10.37,4.93"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="10.37,4.93 -8.37,7.14"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="-8.37,7.14 -180.97,27.49"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="-246.86,22.95 -10.37,-4.93"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="-10.37,-4.93 8.37,-7.14"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.63" priority="3" width="3.14" spreadType="center" shape="8.37,-7.14 244.85,-35.03"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="19.80,177.02 -8.37,7.14"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="-8.37,7.14 -10.37,-4.93"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="-10.37,-4.93 -38.54,-174.81"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="-20.76,-182.78 8.37,-7.14"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="8.37,-7.14 10.37,4.93"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.25" priority="2" width="3.14" spreadType="center" shape="10.37,4.93 39.50,180.57"/>
</edges>
