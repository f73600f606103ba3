<!-- netgen synth split_0_019: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="11.28,-20.20 -11.28,20.20"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="-11.28,20.20 11.28,-20.20"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="100.62,-207.45 11.28,-20.20"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="11.28,-20.20 100.62,-207.45"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="-152.31,194.02 -11.28,20.20"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="12.01" priority="3" width="3.41" spreadType="right" shape="-11.28,20.20 -152.31,194.02"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="9.32" priority="1" width="3.41" spreadType="right" shape="-150.37,-168.80 11.28,-20.20"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="9.32" priority="1" width="3.41" spreadType="right" shape="11.28,-20.20 -150.37,-168.80"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="9.32" priority="1" width="3.41" spreadType="right" shape="125.58,207.77 -11.28,20.20"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="9.32" priority="1" width="3.41" spreadType="right" shape="-11.28,20.20 125.58,207.77"/>
</edges>
