<!-- netgen synth split_0_007: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="-3.64,-19.89 3.64,19.89"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="3.64,19.89 -3.64,-19.89"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="9.36,-273.88 -3.64,-19.89"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="-3.64,-19.89 9.36,-273.88"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="76.58,211.10 3.64,19.89"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="14.30" priority="3" width="3.58" spreadType="right" shape="3.64,19.89 76.58,211.10"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="10.82" priority="1" width="3.58" spreadType="right" shape="-172.75,31.01 -3.64,-19.89"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="10.82" priority="1" width="3.58" spreadType="right" shape="-3.64,-19.89 -172.75,31.01"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="10.82" priority="1" width="3.58" spreadType="right" shape="192.55,-92.82 3.64,19.89"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="10.82" priority="1" width="3.58" spreadType="right" shape="3.64,19.89 192.55,-92.82"/>
</edges>
