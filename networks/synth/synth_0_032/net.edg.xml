<!-- netgen synth synth_0_032: layout t, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="15.04" priority="3" width="3.59" spreadType="right" shape="276.28,-87.16 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="15.04" priority="3" width="3.59" spreadType="right" shape="0.00,0.00 276.28,-87.16"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="1" speed="16.63" priority="3" width="3.01" spreadType="right" shape="-217.09,21.16 -0.31,-2.81"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="1" speed="16.63" priority="3" width="3.01" spreadType="right" shape="0.31,2.81 -216.47,26.78"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="11.96" priority="1" width="3.57" spreadType="right" shape="-95.93,178.90 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="11.96" priority="1" width="3.57" spreadType="right" shape="-0.00,0.00 -95.93,178.90"/>
</edges>
