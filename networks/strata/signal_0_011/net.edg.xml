<!-- netgen strata signal_0_011: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="3" speed="14.08" priority="2" width="3.26" spreadType="right" shape="-160.39,255.07 -23.59,35.56"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="14.08" priority="2" width="3.26" spreadType="right" shape="-21.54,36.84 -158.34,256.35"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="14.08" priority="2" width="3.26" spreadType="right" shape="-198.99,-117.40 -34.40,-22.81"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="3" speed="14.08" priority="2" width="3.26" spreadType="right" shape="-37.02,-18.23 -201.62,-112.83"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="14.08" priority="2" width="3.26" spreadType="right" shape="174.80,-237.91 21.98,-29.92"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="14.08" priority="2" width="3.26" spreadType="right" shape="21.98,-29.92 174.80,-237.91"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="14.08" priority="2" width="3.26" spreadType="right" shape="247.29,102.45 37.52,15.55"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="14.08" priority="2" width="3.26" spreadType="right" shape="37.52,15.55 247.29,102.45"/>
</edges>
