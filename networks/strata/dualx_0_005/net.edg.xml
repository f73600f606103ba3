<!-- netgen strata dualx_0_005: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="3" speed="13.85" priority="3" width="3.06" spreadType="center" shape="193.73,-160.83 32.56,2.49"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="3" speed="13.85" priority="4" width="3.06" spreadType="center" shape="32.56,2.49 -5.08,40.64"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="3" speed="13.85" priority="3" width="3.06" spreadType="center" shape="-5.08,40.64 -166.25,203.96"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="3" speed="13.85" priority="3" width="3.06" spreadType="center" shape="-183.10,150.06 -32.56,-2.49"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="3" speed="13.85" priority="4" width="3.06" spreadType="center" shape="-32.56,-2.49 5.08,-40.64"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="3" speed="13.85" priority="3" width="3.06" spreadType="center" shape="5.08,-40.64 155.62,-193.19"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.56" priority="2" width="3.06" spreadType="center" shape="130.53,253.44 -5.08,40.64"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="1" speed="12.56" priority="4" width="3.06" spreadType="center" shape="-5.08,40.64 -32.56,-2.49"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.56" priority="2" width="3.06" spreadType="center" shape="-32.56,-2.49 -168.17,-215.30"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.56" priority="2" width="3.06" spreadType="center" shape="-123.24,-242.01 5.08,-40.64"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="1" speed="12.56" priority="4" width="3.06" spreadType="center" shape="5.08,-40.64 32.56,2.49"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.56" priority="2" width="3.06" spreadType="center" shape="32.56,2.49 160.89,203.86"/>
</edges>
