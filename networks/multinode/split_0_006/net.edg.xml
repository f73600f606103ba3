<!-- netgen synth split_0_006: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="15.57" priority="3" width="3.14" spreadType="center" shape="204.69,-12.74 7.93,10.46"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="15.57" priority="4" width="3.14" spreadType="center" shape="7.93,10.46 -4.22,11.90"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="15.57" priority="3" width="3.14" spreadType="center" shape="-4.22,11.90 -200.98,35.09"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="15.57" priority="3" width="3.14" spreadType="center" shape="-180.54,9.89 -7.93,-10.46"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="15.57" priority="4" width="3.14" spreadType="center" shape="-7.93,-10.46 4.22,-11.90"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="15.57" priority="3" width="3.14" spreadType="center" shape="4.22,-11.90 176.83,-32.25"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="14.63" priority="2" width="3.14" spreadType="center" shape="34.73,246.81 -4.22,11.90"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="14.63" priority="4" width="3.14" spreadType="center" shape="-4.22,11.90 -7.93,-10.46"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="14.63" priority="2" width="3.14" spreadType="center" shape="-7.93,-10.46 -46.89,-245.38"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="14.63" priority="2" width="3.14" spreadType="center" shape="-23.95,-181.78 4.22,-11.90"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="14.63" priority="4" width="3.14" spreadType="center" shape="4.22,-11.90 7.93,10.46"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="14.63" priority="2" width="3.14" spreadType="center" shape="7.93,10.46 36.10,180.34"/>
</edges>
