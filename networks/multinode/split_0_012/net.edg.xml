<!-- netgen synth split_0_012: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="-9.08,-6.77 9.08,6.77"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="9.08,6.77 -9.08,-6.77"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="-177.41,-91.78 -9.08,-6.77"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="-9.08,-6.77 -177.41,-91.78"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="189.08,113.46 9.08,6.77"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="12.44" priority="3" width="3.42" spreadType="right" shape="9.08,6.77 189.08,113.46"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="10.87" priority="1" width="3.42" spreadType="right" shape="-97.88,173.01 -9.08,-6.77"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="10.87" priority="1" width="3.42" spreadType="right" shape="-9.08,-6.77 -97.88,173.01"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="10.87" priority="1" width="3.42" spreadType="right" shape="215.37,-107.96 9.08,6.77"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="10.87" priority="1" width="3.42" spreadType="right" shape="9.08,6.77 215.37,-107.96"/>
</edges>
