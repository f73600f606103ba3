<!-- netgen strata signal_0_004: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="3" speed="18.85" priority="2" width="3.21" spreadType="right" shape="71.98,291.35 8.64,40.83"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="3" speed="18.85" priority="2" width="3.21" spreadType="right" shape="11.80,40.03 75.14,290.55"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="18.85" priority="2" width="3.21" spreadType="right" shape="-285.71,56.49 -41.53,5.89"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="18.85" priority="2" width="3.21" spreadType="right" shape="-40.45,11.09 -284.64,61.68"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="2" speed="18.85" priority="2" width="3.21" spreadType="right" shape="-76.73,-280.40 -10.68,-43.70"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="2" speed="18.85" priority="2" width="3.21" spreadType="right" shape="-13.49,-42.91 -79.54,-279.61"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="18.85" priority="2" width="3.21" spreadType="right" shape="232.75,-12.71 37.21,-2.03"/>
    <edge id="A3_out" from="C" to="A3" numLanes="3" speed="18.85" priority="2" width="3.21" spreadType="right" shape="37.21,-2.03 232.75,-12.71"/>
</edges>
