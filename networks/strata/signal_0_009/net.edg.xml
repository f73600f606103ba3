<!-- netgen strata signal_0_009: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="16.32" priority="2" width="3.51" spreadType="right" shape="127.73,-188.33 23.16,-30.27"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="18.80,-33.15 123.38,-191.21"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="158.39,177.36 25.35,31.76"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="29.35,28.11 162.38,173.71"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="-169.12,226.88 -26.71,35.83"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="16.32" priority="2" width="3.51" spreadType="right" shape="-26.71,35.83 -169.12,226.88"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="-177.54,-162.53 -30.91,-30.94"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="3" speed="16.32" priority="2" width="3.51" spreadType="right" shape="-34.10,-27.39 -180.73,-158.98"/>
</edges>
