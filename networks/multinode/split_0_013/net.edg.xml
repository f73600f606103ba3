<!-- netgen synth split_0_013: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="15.22,-10.52 -15.22,10.52"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="-15.22,10.52 15.22,-10.52"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="187.70,-106.90 15.22,-10.52"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="15.22,-10.52 187.70,-106.90"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="-195.13,138.36 -15.22,10.52"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="14.44" priority="3" width="3.44" spreadType="right" shape="-15.22,10.52 -195.13,138.36"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="9.01" priority="1" width="3.44" spreadType="right" shape="-29.80,-216.98 15.22,-10.52"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="9.01" priority="1" width="3.44" spreadType="right" shape="15.22,-10.52 -29.80,-216.98"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="9.01" priority="1" width="3.44" spreadType="right" shape="190.82,131.77 -15.22,10.52"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="9.01" priority="1" width="3.44" spreadType="right" shape="-15.22,10.52 190.82,131.77"/>
</edges>
