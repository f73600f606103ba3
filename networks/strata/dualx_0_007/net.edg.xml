<!-- netgen strata dualx_0_007: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="3" speed="14.12" priority="3" width="3.54" spreadType="center" shape="-216.31,-98.87 4.74,-21.34"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="3" speed="14.12" priority="3" width="3.54" spreadType="center" shape="4.74,-21.34 225.79,56.18"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="3" speed="14.12" priority="3" width="3.54" spreadType="center" shape="158.27,78.52 -4.74,21.34"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="3" speed="14.12" priority="3" width="3.54" spreadType="center" shape="-4.74,21.34 -167.76,-35.83"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="1" speed="13.56" priority="2" width="3.54" spreadType="right" shape="56.36,-253.67 4.74,-21.34"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="1" speed="13.56" priority="2" width="3.54" spreadType="right" shape="4.74,-21.34 56.36,-253.67"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="1" speed="13.56" priority="4" width="3.54" spreadType="right" shape="4.74,-21.34 -4.74,21.34"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="1" speed="13.56" priority="4" width="3.54" spreadType="right" shape="-4.74,21.34 4.74,-21.34"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="1" speed="13.56" priority="2" width="3.54" spreadType="right" shape="-51.56,232.06 -4.74,21.34"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="1" speed="13.56" priority="2" width="3.54" spreadType="right" shape="-4.74,21.34 -51.56,232.06"/>
</edges>
