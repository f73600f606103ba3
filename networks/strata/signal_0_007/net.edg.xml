<!-- netgen strata signal_0_007: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="4" speed="17.46" priority="2" width="3.43" spreadType="right" shape="-132.33,212.43 -21.74,31.94"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="3" speed="17.46" priority="2" width="3.43" spreadType="right" shape="-18.59,33.87 -129.18,214.36"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="17.46" priority="2" width="3.43" spreadType="right" shape="-239.39,-133.44 -33.20,-18.51"/>
    <edge id="A1_out" from="C" to="A1" numLanes="3" speed="17.46" priority="2" width="3.43" spreadType="right" shape="-33.20,-18.51 -239.39,-133.44"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="4" speed="17.46" priority="2" width="3.43" spreadType="right" shape="139.85,-247.04 22.99,-36.31"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="3" speed="17.46" priority="2" width="3.43" spreadType="right" shape="18.63,-38.73 135.50,-249.45"/>
    <edge id="A3_in" from="A3" to="C" numLanes="3" speed="17.46" priority="2" width="3.43" spreadType="right" shape="180.52,122.62 37.02,25.15"/>
    <edge id="A3_out" from="C" to="A3" numLanes="3" speed="17.46" priority="2" width="3.43" spreadType="right" shape="37.02,25.15 180.52,122.62"/>
</edges>
