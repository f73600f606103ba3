<!-- netgen synth split_0_002: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="-6.81,-8.51 6.81,8.51"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="6.81,8.51 -6.81,-8.51"/>
    <edge id="W_in" from="W" to="S1" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="-134.09,-225.41 -6.81,-8.51"/>
    <edge id="W_out" from="S1" to="W" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="-6.81,-8.51 -134.09,-225.41"/>
    <edge id="E_in" from="E" to="S2" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="165.16,136.97 6.81,8.51"/>
    <edge id="E_out" from="S2" to="E" numLanes="1" speed="15.53" priority="3" width="3.21" spreadType="right" shape="6.81,8.51 165.16,136.97"/>
    <edge id="N_in" from="N" to="S1" numLanes="2" speed="8.06" priority="1" width="3.21" spreadType="right" shape="-152.04,122.24 -6.81,-8.51"/>
    <edge id="N_out" from="S1" to="N" numLanes="2" speed="8.06" priority="1" width="3.21" spreadType="right" shape="-6.81,-8.51 -152.04,122.24"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="8.06" priority="1" width="3.21" spreadType="right" shape="-174.36,171.62 6.81,8.51"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="8.06" priority="1" width="3.21" spreadType="right" shape="6.81,8.51 -174.36,171.62"/>
</edges>
