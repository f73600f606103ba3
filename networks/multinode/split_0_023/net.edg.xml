<!-- netgen synth split_0_023: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="-19.36,2.59 19.36,-2.59"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="19.36,-2.59 -19.36,2.59"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="-219.73,49.39 -19.36,2.59"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="-19.36,2.59 -219.73,49.39"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="224.69,3.38 19.36,-2.59"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="12.69" priority="3" width="3.02" spreadType="right" shape="19.36,-2.59 224.69,3.38"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="11.72" priority="1" width="3.02" spreadType="right" shape="38.22,176.22 -19.36,2.59"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="11.72" priority="1" width="3.02" spreadType="right" shape="-19.36,2.59 38.22,176.22"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="11.72" priority="1" width="3.02" spreadType="right" shape="56.03,193.54 19.36,-2.59"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="11.72" priority="1" width="3.02" spreadType="right" shape="19.36,-2.59 56.03,193.54"/>
</edges>
