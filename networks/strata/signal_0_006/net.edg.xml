<!-- netgen strata signal_0_006: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="19.02" priority="2" width="3.57" spreadType="right" shape="24.07,259.67 3.45,37.22"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="19.02" priority="2" width="3.57" spreadType="right" shape="3.45,37.22 24.07,259.67"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="19.02" priority="2" width="3.57" spreadType="right" shape="-272.63,24.65 -42.19,1.48"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="19.02" priority="2" width="3.57" spreadType="right" shape="-41.64,6.94 -272.08,30.11"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="19.02" priority="2" width="3.57" spreadType="right" shape="-38.12,-220.92 -7.32,-42.43"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="19.02" priority="2" width="3.57" spreadType="right" shape="-7.32,-42.43 -38.12,-220.92"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="2" speed="19.02" priority="2" width="3.57" spreadType="right" shape="258.90,-93.10 42.00,-12.67"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="2" speed="19.02" priority="2" width="3.57" spreadType="right" shape="40.11,-17.78 257.00,-98.21"/>
</edges>
