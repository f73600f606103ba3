<!-- netgen strata dualx_0_015: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="3" speed="13.58" priority="3" width="3.28" spreadType="center" shape="-224.32,-54.62 -6.27,-30.31"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="3" speed="13.58" priority="3" width="3.28" spreadType="center" shape="-6.27,-30.31 211.78,-6.01"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="3" speed="13.58" priority="3" width="3.28" spreadType="center" shape="217.57,53.87 6.27,30.31"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="3" speed="13.58" priority="3" width="3.28" spreadType="center" shape="6.27,30.31 -205.03,6.76"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="2" speed="12.58" priority="2" width="3.28" spreadType="right" shape="-43.73,-211.41 -6.27,-30.31"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="2" speed="12.58" priority="2" width="3.28" spreadType="right" shape="-6.27,-30.31 -43.73,-211.41"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="2" speed="12.58" priority="4" width="3.28" spreadType="right" shape="-6.27,-30.31 6.27,30.31"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="2" speed="12.58" priority="4" width="3.28" spreadType="right" shape="6.27,30.31 -6.27,-30.31"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="2" speed="12.58" priority="2" width="3.28" spreadType="right" shape="42.51,205.54 6.27,30.31"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="2" speed="12.58" priority="2" width="3.28" spreadType="right" shape="6.27,30.31 42.51,205.54"/>
</edges>
