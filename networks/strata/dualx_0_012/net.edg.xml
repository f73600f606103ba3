<!-- netgen strata dualx_0_012: long_dual_crossing, nodes Xm,Xp -->
<edges>
    <edge id="Ap_in" from="Ap0" to="Xp" numLanes="3" speed="15.62" priority="3" width="3.59" spreadType="center" shape="-104.86,-187.24 19.80,-21.42"/>
    <edge id="Ap_out" from="Xp" to="Ap1" numLanes="3" speed="15.62" priority="3" width="3.59" spreadType="center" shape="19.80,-21.42 144.46,144.40"/>
    <edge id="Am_in" from="Am0" to="Xm" numLanes="3" speed="15.62" priority="3" width="3.59" spreadType="center" shape="134.48,226.65 -19.80,21.42"/>
    <edge id="Am_out" from="Xm" to="Am1" numLanes="3" speed="15.62" priority="3" width="3.59" spreadType="center" shape="-19.80,21.42 -174.09,-183.80"/>
    <edge id="B0_in" from="B0" to="Xp" numLanes="2" speed="13.04" priority="2" width="3.59" spreadType="right" shape="195.42,-211.42 19.80,-21.42"/>
    <edge id="B0_out" from="Xp" to="B0" numLanes="2" speed="13.04" priority="2" width="3.59" spreadType="right" shape="19.80,-21.42 195.42,-211.42"/>
    <edge id="B_mid_f" from="Xp" to="Xm" numLanes="2" speed="13.04" priority="4" width="3.59" spreadType="right" shape="19.80,-21.42 -19.80,21.42"/>
    <edge id="B_mid_b" from="Xm" to="Xp" numLanes="2" speed="13.04" priority="4" width="3.59" spreadType="right" shape="-19.80,21.42 19.80,-21.42"/>
    <edge id="B1_in" from="B1" to="Xm" numLanes="2" speed="13.04" priority="2" width="3.59" spreadType="right" shape="-163.65,177.05 -19.80,21.42"/>
    <edge id="B1_out" from="Xm" to="B1" numLanes="2" speed="13.04" priority="2" width="3.59" spreadType="right" shape="-19.80,21.42 -163.65,177.05"/>
</edges>
