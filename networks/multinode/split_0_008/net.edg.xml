<!-- netgen synth split_0_008: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="16.65" priority="3" width="3.27" spreadType="center" shape="-80.76,-243.04 8.35,-12.01"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="16.65" priority="4" width="3.27" spreadType="center" shape="8.35,-12.01 13.84,2.23"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="16.65" priority="3" width="3.27" spreadType="center" shape="13.84,2.23 102.96,233.25"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="16.65" priority="3" width="3.27" spreadType="center" shape="71.25,218.39 -8.35,12.01"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="16.65" priority="4" width="3.27" spreadType="center" shape="-8.35,12.01 -13.84,-2.23"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="16.65" priority="3" width="3.27" spreadType="center" shape="-13.84,-2.23 -93.45,-208.61"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="13.87" priority="2" width="3.27" spreadType="center" shape="179.35,-70.71 13.84,2.23"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="13.87" priority="4" width="3.27" spreadType="center" shape="13.84,2.23 -8.35,12.01"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="13.87" priority="2" width="3.27" spreadType="center" shape="-8.35,12.01 -173.86,84.95"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="13.87" priority="2" width="3.27" spreadType="center" shape="-180.46,71.20 -13.84,-2.23"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="13.87" priority="4" width="3.27" spreadType="center" shape="-13.84,-2.23 8.35,-12.01"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="13.87" priority="2" width="3.27" spreadType="center" shape="8.35,-12.01 174.97,-85.44"/>
</edges>
