<!-- netgen synth split_0_000: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="15.78" priority="3" width="3.19" spreadType="center" shape="72.03,-231.24 7.86,-3.63"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="15.78" priority="4" width="3.19" spreadType="center" shape="7.86,-3.63 3.29,12.56"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="15.78" priority="3" width="3.19" spreadType="center" shape="3.29,12.56 -60.88,240.17"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="15.78" priority="3" width="3.19" spreadType="center" shape="-75.99,245.29 -7.86,3.63"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="15.78" priority="4" width="3.19" spreadType="center" shape="-7.86,3.63 -3.29,-12.56"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="15.78" priority="3" width="3.19" spreadType="center" shape="-3.29,-12.56 64.85,-254.22"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="13.76" priority="2" width="3.19" spreadType="center" shape="178.40,152.81 3.29,12.56"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="13.76" priority="4" width="3.19" spreadType="center" shape="3.29,12.56 -7.86,3.63"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="13.76" priority="2" width="3.19" spreadType="center" shape="-7.86,3.63 -182.97,-136.62"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="13.76" priority="2" width="3.19" spreadType="center" shape="-157.17,-135.80 -3.29,-12.56"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="13.76" priority="4" width="3.19" spreadType="center" shape="-3.29,-12.56 7.86,-3.63"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="13.76" priority="2" width="3.19" spreadType="center" shape="7.86,-3.63 161.73,119.61"/>
</edges>
