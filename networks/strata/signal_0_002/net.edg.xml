<!-- netgen strata signal_0_002: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="18.98" priority="2" width="3.24" spreadType="right" shape="222.57,-78.74 40.69,-14.40"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="18.98" priority="2" width="3.24" spreadType="right" shape="40.69,-14.40 222.57,-78.74"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="18.98" priority="2" width="3.24" spreadType="right" shape="49.87,279.72 7.47,41.89"/>
    <edge id="A1_out" from="C" to="A1" numLanes="3" speed="18.98" priority="2" width="3.24" spreadType="right" shape="7.47,41.89 49.87,279.72"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="3" speed="18.98" priority="2" width="3.24" spreadType="right" shape="-284.83,-2.02 -41.79,-2.56"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="3" speed="18.98" priority="2" width="3.24" spreadType="right" shape="-41.78,2.74 -284.82,3.27"/>
    <edge id="A3_in" from="A3" to="C" numLanes="2" speed="18.98" priority="2" width="3.24" spreadType="right" shape="-34.01,-219.16 -6.15,-39.64"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="18.98" priority="2" width="3.24" spreadType="right" shape="-6.15,-39.64 -34.01,-219.16"/>
</edges>
