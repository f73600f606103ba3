<!-- netgen synth split_0_021: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="71.89,-250.19 13.80,-2.80"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="13.80,-2.80 8.77,18.60"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="8.77,18.60 -49.32,265.99"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="-66.34,226.55 -13.80,2.80"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="-13.80,2.80 -8.77,-18.60"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="15.32" priority="3" width="3.25" spreadType="center" shape="-8.77,-18.60 43.76,-242.34"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="211.49,160.44 8.77,18.60"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="8.77,18.60 -13.80,2.80"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="-13.80,2.80 -216.52,-139.04"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="-219.33,-165.92 -8.77,-18.60"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="-8.77,-18.60 13.80,-2.80"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="12.71" priority="2" width="3.25" spreadType="center" shape="13.80,-2.80 224.35,144.52"/>
</edges>
