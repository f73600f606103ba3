<!-- netgen synth split_0_004: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="16.21" priority="3" width="3.37" spreadType="center" shape="180.50,-32.73 10.47,5.77"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="16.21" priority="4" width="3.37" spreadType="center" shape="10.47,5.77 -14.09,11.33"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="16.21" priority="3" width="3.37" spreadType="center" shape="-14.09,11.33 -184.11,49.84"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="16.21" priority="3" width="3.37" spreadType="center" shape="-227.60,43.40 -10.47,-5.77"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="16.21" priority="4" width="3.37" spreadType="center" shape="-10.47,-5.77 14.09,-11.33"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="16.21" priority="3" width="3.37" spreadType="center" shape="14.09,-11.33 231.21,-60.51"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="11.89" priority="2" width="3.37" spreadType="center" shape="-59.31,225.14 -14.09,11.33"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="11.89" priority="4" width="3.37" spreadType="center" shape="-14.09,11.33 -10.47,-5.77"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="11.89" priority="2" width="3.37" spreadType="center" shape="-10.47,-5.77 34.76,-219.58"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="11.89" priority="2" width="3.37" spreadType="center" shape="52.72,-193.98 14.09,-11.33"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="11.89" priority="4" width="3.37" spreadType="center" shape="14.09,-11.33 10.47,5.77"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="11.89" priority="2" width="3.37" spreadType="center" shape="10.47,5.77 -28.17,188.42"/>
</edges>
