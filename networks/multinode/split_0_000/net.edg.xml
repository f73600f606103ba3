<!-- netgen synth split_0_000: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="77.58,-246.60 9.44,-4.94"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="9.44,-4.94 3.69,15.46"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="3.69,15.46 -64.45,257.12"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="-70.32,220.88 -9.44,4.94"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="-9.44,4.94 -3.69,-15.46"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="15.76" priority="3" width="3.19" spreadType="center" shape="-3.69,-15.46 57.19,-231.39"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="157.57,138.70 3.69,15.46"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="3.69,15.46 -9.44,4.94"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="-9.44,4.94 -163.32,-118.30"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="-151.06,-133.48 -3.69,-15.46"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="-3.69,-15.46 9.44,-4.94"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="13.95" priority="2" width="3.19" spreadType="center" shape="9.44,-4.94 156.81,113.09"/>
</edges>
