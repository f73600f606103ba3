<!-- netgen synth split_0_010: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="-8.88,-7.61 8.88,7.61"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="8.88,7.61 -8.88,-7.61"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="-176.62,-114.81 -8.88,-7.61"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="-8.88,-7.61 -176.62,-114.81"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="184.32,174.00 8.88,7.61"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="15.29" priority="3" width="3.07" spreadType="right" shape="8.88,7.61 184.32,174.00"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="11.13" priority="1" width="3.07" spreadType="right" shape="-156.18,183.39 -8.88,-7.61"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="11.13" priority="1" width="3.07" spreadType="right" shape="-8.88,-7.61 -156.18,183.39"/>
    <edge id="S_in" from="S" to="S2" numLanes="1" speed="11.13" priority="1" width="3.07" spreadType="right" shape="-135.70,175.56 8.88,7.61"/>
    <edge id="S_out" from="S2" to="S" numLanes="1" speed="11.13" priority="1" width="3.07" spreadType="right" shape="8.88,7.61 -135.70,175.56"/>
</edges>
