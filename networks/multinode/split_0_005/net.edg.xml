<!-- netgen synth split_0_005: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="-79.25,-209.42 1.91,-15.97"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="1.91,-15.97 10.69,4.96"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="10.69,4.96 91.85,198.41"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="71.31,190.50 -1.91,15.97"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="-1.91,15.97 -10.69,-4.96"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="2" speed="13.05" priority="3" width="3.23" spreadType="center" shape="-10.69,-4.96 -83.91,-179.48"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="159.86,-125.47 10.69,4.96"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="10.69,4.96 -1.91,15.97"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="-1.91,15.97 -151.08,146.39"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="-183.40,146.05 -10.69,-4.96"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="-10.69,-4.96 1.91,-15.97"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="11.05" priority="2" width="3.23" spreadType="center" shape="1.91,-15.97 174.62,-166.97"/>
</edges>
