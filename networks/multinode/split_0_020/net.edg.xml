<!-- netgen synth split_0_020: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="3.03,20.74 -3.03,-20.74"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="-3.03,-20.74 3.03,20.74"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="20.35,218.27 3.03,20.74"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="3.03,20.74 20.35,218.27"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="-66.43,-187.02 -3.03,-20.74"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="15.09" priority="3" width="3.09" spreadType="right" shape="-3.03,-20.74 -66.43,-187.02"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="8.82" priority="1" width="3.09" spreadType="right" shape="215.79,77.30 3.03,20.74"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="8.82" priority="1" width="3.09" spreadType="right" shape="3.03,20.74 215.79,77.30"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="8.82" priority="1" width="3.09" spreadType="right" shape="-178.01,39.01 -3.03,-20.74"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="8.82" priority="1" width="3.09" spreadType="right" shape="-3.03,-20.74 -178.01,39.01"/>
</edges>
