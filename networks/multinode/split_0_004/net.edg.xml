<!-- netgen synth split_0_004: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xpm" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="225.80,-39.41 8.67,9.76"/>
    <edge id="Ap_mid" from="Xpm" to="Xpp" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="8.67,9.76 -13.88,14.87"/>
    <edge id="Ap_out" from="Xpp" to="Ap1" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="-13.88,14.87 -231.01,64.04"/>
    <edge id="Am_in" from="Am0" to="Xmp" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="-221.80,38.51 -8.67,-9.76"/>
    <edge id="Am_mid" from="Xmp" to="Xmm" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="-8.67,-9.76 13.88,-14.87"/>
    <edge id="Am_out" from="Xmm" to="Am1" numLanes="1" speed="13.89" priority="3" width="3.37" spreadType="center" shape="13.88,-14.87 227.01,-63.13"/>
    <edge id="Bp_in" from="Bp0" to="Xpp" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="-52.51,197.51 -13.88,14.87"/>
    <edge id="Bp_mid" from="Xpp" to="Xmp" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="-13.88,14.87 -8.67,-9.76"/>
    <edge id="Bp_out" from="Xmp" to="Bp1" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="-8.67,-9.76 29.97,-192.41"/>
    <edge id="Bm_in" from="Bm0" to="Xmm" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="54.83,-208.45 13.88,-14.87"/>
    <edge id="Bm_mid" from="Xmm" to="Xpm" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="13.88,-14.87 8.67,9.76"/>
    <edge id="Bm_out" from="Xpm" to="Bm1" numLanes="1" speed="11.19" priority="2" width="3.37" spreadType="center" shape="8.67,9.76 -32.28,203.35"/>
</edges>
