<!-- netgen strata signal_0_013: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="116.06,251.91 17.64,41.30"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="20.37,40.03 118.80,250.63"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="15.05" priority="2" width="3.43" spreadType="right" shape="-214.31,86.93 -36.04,12.56"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="-34.28,16.78 -212.54,91.16"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="-138.08,-238.00 -17.26,-33.34"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="-20.85,-31.22 -141.67,-235.88"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="211.81,-53.97 37.27,-9.50"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="15.05" priority="2" width="3.43" spreadType="right" shape="37.27,-9.50 211.81,-53.97"/>
</edges>
