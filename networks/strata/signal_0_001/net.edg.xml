<!-- netgen strata signal_0_001: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="16.19" priority="2" width="3.35" spreadType="right" shape="213.91,23.98 39.30,6.40"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="3" speed="16.19" priority="2" width="3.35" spreadType="right" shape="39.79,1.56 214.40,19.14"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="16.19" priority="2" width="3.35" spreadType="right" shape="15.11,301.37 0.60,43.48"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="16.19" priority="2" width="3.35" spreadType="right" shape="4.28,43.27 18.79,301.17"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="16.19" priority="2" width="3.35" spreadType="right" shape="-251.89,-51.60 -38.22,-7.83"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="16.19" priority="2" width="3.35" spreadType="right" shape="-38.22,-7.83 -251.89,-51.60"/>
</edges>
