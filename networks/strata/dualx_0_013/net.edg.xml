<!-- netgen strata dualx_0_013: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="3" speed="14.10" priority="3" width="3.53" spreadType="center" shape="75.89,-201.66 35.41,-21.82"/>
    <edge id="Ap_mid1" from="Xpm" to="Xpp" numLanes="3" speed="14.10" priority="4" width="3.53" spreadType="center" shape="35.41,-21.82 25.23,23.43"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="3" speed="14.10" priority="3" width="3.53" spreadType="center" shape="25.23,23.43 -15.25,203.27"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="3" speed="14.10" priority="3" width="3.53" spreadType="center" shape="-85.79,245.63 -35.41,21.82"/>
    <edge id="Am_mid1" from="Xmp" to="Xmm" numLanes="3" speed="14.10" priority="4" width="3.53" spreadType="center" shape="-35.41,21.82 -25.23,-23.43"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="3" speed="14.10" priority="3" width="3.53" spreadType="center" shape="-25.23,-23.43 25.14,-247.24"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="2" speed="13.56" priority="2" width="3.53" spreadType="center" shape="276.16,30.09 25.23,23.43"/>
    <edge id="Bp_mid1" from="Xpp" to="Xmp" numLanes="2" speed="13.56" priority="4" width="3.53" spreadType="center" shape="25.23,23.43 -35.41,21.82"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="2" speed="13.56" priority="2" width="3.53" spreadType="center" shape="-35.41,21.82 -286.34,15.15"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="2" speed="13.56" priority="2" width="3.53" spreadType="center" shape="-278.65,-30.16 -25.23,-23.43"/>
    <edge id="Bm_mid1" from="Xmm" to="Xpm" numLanes="2" speed="13.56" priority="4" width="3.53" spreadType="center" shape="-25.23,-23.43 35.41,-21.82"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="2" speed="13.56" priority="2" width="3.53" spreadType="center" shape="35.41,-21.82 288.83,-15.09"/>
</edges>
