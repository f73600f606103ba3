<!-- netgen strata dualx_0_008: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="16.77" priority="3" width="3.31" spreadType="center" shape="-229.99,-134.80 -10.39,-35.11"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="2" speed="16.77" priority="4" width="3.31" spreadType="center" shape="-10.39,-35.11 35.44,-14.30"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="16.77" priority="3" width="3.31" spreadType="center" shape="35.44,-14.30 255.04,85.39"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="16.77" priority="3" width="3.31" spreadType="center" shape="196.13,119.43 10.39,35.11"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="2" speed="16.77" priority="4" width="3.31" spreadType="center" shape="10.39,35.11 -35.44,14.30"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="16.77" priority="3" width="3.31" spreadType="center" shape="-35.44,14.30 -221.19,-70.02"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="12.00" priority="2" width="3.31" spreadType="center" shape="113.84,-168.87 35.44,-14.30"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="2" speed="12.00" priority="4" width="3.31" spreadType="center" shape="35.44,-14.30 10.39,35.11"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="12.00" priority="2" width="3.31" spreadType="center" shape="10.39,35.11 -68.01,189.67"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="12.00" priority="2" width="3.31" spreadType="center" shape="-116.69,174.50 -35.44,14.30"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="2" speed="12.00" priority="4" width="3.31" spreadType="center" shape="-35.44,14.30 -10.39,-35.11"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="12.00" priority="2" width="3.31" spreadType="center" shape="-10.39,-35.11 70.86,-195.30"/>
</edges>
