<!-- netgen strata signal_0_005: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="14.09" priority="2" width="3.41" spreadType="right" shape="272.57,-105.38 41.75,-16.14"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.09" priority="2" width="3.41" spreadType="right" shape="41.75,-16.14 272.57,-105.38"/>
    <edge id="A1_in" from="A1" to="C" numLanes="3" speed="14.09" priority="2" width="3.41" spreadType="right" shape="64.83,284.36 8.28,36.34"/>
    <edge id="A1_out" from="C" to="A1" numLanes="3" speed="14.09" priority="2" width="3.41" spreadType="right" shape="8.28,36.34 64.83,284.36"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="14.09" priority="2" width="3.41" spreadType="right" shape="-217.25,84.38 -37.43,14.54"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="14.09" priority="2" width="3.41" spreadType="right" shape="-37.43,14.54 -217.25,84.38"/>
</edges>
