<!-- netgen strata signal_0_012: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="18.85" priority="2" width="3.36" spreadType="right" shape="-134.60,162.76 -25.00,30.23"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="18.85" priority="2" width="3.36" spreadType="right" shape="-25.00,30.23 -134.60,162.76"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="18.85" priority="2" width="3.36" spreadType="right" shape="-242.17,-148.00 -37.62,-24.06"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="3" speed="18.85" priority="2" width="3.36" spreadType="right" shape="-38.74,-22.21 -243.29,-146.14"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="18.85" priority="2" width="3.36" spreadType="right" shape="111.64,-194.68 18.07,-31.50"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="18.85" priority="2" width="3.36" spreadType="right" shape="18.07,-31.50 111.64,-194.68"/>
</edges>
