<!-- netgen strata signal_0_008: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="3" speed="18.92" priority="2" width="3.43" spreadType="right" shape="193.54,-225.99 28.19,-29.97"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="3" speed="18.92" priority="2" width="3.43" spreadType="right" shape="24.79,-32.83 190.15,-228.85"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="3" speed="18.92" priority="2" width="3.43" spreadType="right" shape="140.37,179.76 25.11,34.58"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="18.92" priority="2" width="3.43" spreadType="right" shape="27.98,32.30 143.24,177.49"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="3" speed="18.92" priority="2" width="3.43" spreadType="right" shape="-166.93,150.39 -29.24,24.56"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="3" speed="18.92" priority="2" width="3.43" spreadType="right" shape="-27.09,26.92 -164.77,152.74"/>
</edges>
