<!-- netgen synth split_0_001: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="8.98,-13.31 -8.98,13.31"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="-8.98,13.31 8.98,-13.31"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="127.20,-223.91 8.98,-13.31"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="8.98,-13.31 127.20,-223.91"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="-77.35,184.61 -8.98,13.31"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="12.17" priority="3" width="3.48" spreadType="right" shape="-8.98,13.31 -77.35,184.61"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="11.90" priority="1" width="3.48" spreadType="right" shape="-164.04,-86.71 8.98,-13.31"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="11.90" priority="1" width="3.48" spreadType="right" shape="8.98,-13.31 -164.04,-86.71"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="11.90" priority="1" width="3.48" spreadType="right" shape="166.39,160.99 -8.98,13.31"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="11.90" priority="1" width="3.48" spreadType="right" shape="-8.98,13.31 166.39,160.99"/>
</edges>
