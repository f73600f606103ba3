<!-- netgen strata signal_0_003: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="-138.50,231.27 -20.17,33.68"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="18.04" priority="2" width="3.44" spreadType="right" shape="-20.17,33.68 -138.50,231.27"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="-262.67,-69.14 -39.47,-10.39"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="-39.47,-10.39 -262.67,-69.14"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="137.42,-221.57 21.59,-34.82"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="21.59,-34.82 137.42,-221.57"/>
    <edge id="A3_in" from="A3" to="C" numLanes="3" speed="18.04" priority="2" width="3.44" spreadType="right" shape="209.05,78.54 38.23,14.36"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="18.04" priority="2" width="3.44" spreadType="right" shape="38.23,14.36 209.05,78.54"/>
</edges>
