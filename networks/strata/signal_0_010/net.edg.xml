<!-- netgen strata signal_0_010: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="14.95" priority="2" width="3.49" spreadType="right" shape="-113.88,-220.41 -18.93,-36.64"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="14.95" priority="2" width="3.49" spreadType="right" shape="-18.93,-36.64 -113.88,-220.41"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="14.95" priority="2" width="3.49" spreadType="right" shape="195.19,-85.30 36.26,-14.31"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="14.95" priority="2" width="3.49" spreadType="right" shape="34.85,-17.45 193.78,-88.44"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="14.95" priority="2" width="3.49" spreadType="right" shape="190.11,217.19 27.64,31.58"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="14.95" priority="2" width="3.49" spreadType="right" shape="27.64,31.58 190.11,217.19"/>
</edges>
