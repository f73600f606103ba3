<!-- netgen strata signal_0_015: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="4" speed="16.09" priority="2" width="3.41" spreadType="right" shape="-196.42,145.25 -33.78,22.24"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="16.09" priority="2" width="3.41" spreadType="right" shape="-30.60,26.45 -193.24,149.46"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="16.09" priority="2" width="3.41" spreadType="right" shape="-143.36,-236.84 -21.09,-38.58"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="3" speed="16.09" priority="2" width="3.41" spreadType="right" shape="-25.01,-36.17 -147.28,-234.42"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="3" speed="16.09" priority="2" width="3.41" spreadType="right" shape="200.49,-222.59 30.43,-30.18"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="3" speed="16.09" priority="2" width="3.41" spreadType="right" shape="26.21,-33.91 196.27,-226.32"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="3" speed="16.09" priority="2" width="3.41" spreadType="right" shape="161.66,186.27 23.13,27.96"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="3" speed="16.09" priority="2" width="3.41" spreadType="right" shape="24.64,26.64 163.17,184.96"/>
</edges>
