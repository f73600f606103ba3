<!-- netgen synth split_0_016: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="16.07" priority="3" width="3.49" spreadType="center" shape="245.42,-21.68 14.24,8.67"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="16.07" priority="4" width="3.49" spreadType="center" shape="14.24,8.67 -4.43,11.12"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="16.07" priority="3" width="3.49" spreadType="center" shape="-4.43,11.12 -235.61,41.46"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="16.07" priority="3" width="3.49" spreadType="center" shape="-248.82,22.13 -14.24,-8.67"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="16.07" priority="4" width="3.49" spreadType="center" shape="-14.24,-8.67 4.43,-11.12"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="16.07" priority="3" width="3.49" spreadType="center" shape="4.43,-11.12 239.01,-41.91"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.65" priority="2" width="3.49" spreadType="center" shape="80.66,182.63 -4.43,11.12"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="12.65" priority="4" width="3.49" spreadType="center" shape="-4.43,11.12 -14.24,-8.67"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.65" priority="2" width="3.49" spreadType="center" shape="-14.24,-8.67 -99.33,-180.18"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.65" priority="2" width="3.49" spreadType="center" shape="-99.11,-219.81 4.43,-11.12"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="12.65" priority="4" width="3.49" spreadType="center" shape="4.43,-11.12 14.24,8.67"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.65" priority="2" width="3.49" spreadType="center" shape="14.24,8.67 117.78,217.36"/>
</edges>
