<!-- netgen synth split_0_003: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="9.85,11.88 -9.85,-11.88"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="-9.85,-11.88 9.85,11.88"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="133.87,151.35 9.85,11.88"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="9.85,11.88 133.87,151.35"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="-183.84,-136.82 -9.85,-11.88"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="12.91" priority="3" width="3.04" spreadType="right" shape="-9.85,-11.88 -183.84,-136.82"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="8.21" priority="1" width="3.04" spreadType="right" shape="245.56,-74.32 9.85,11.88"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="8.21" priority="1" width="3.04" spreadType="right" shape="9.85,11.88 245.56,-74.32"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="8.21" priority="1" width="3.04" spreadType="right" shape="174.11,-128.25 -9.85,-11.88"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="8.21" priority="1" width="3.04" spreadType="right" shape="-9.85,-11.88 174.11,-128.25"/>
</edges>
