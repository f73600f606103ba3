<!-- netgen synth split_0_017: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="16.66,-5.02 -16.66,5.02"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="-16.66,5.02 16.66,-5.02"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="227.36,-74.89 16.66,-5.02"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="16.66,-5.02 227.36,-74.89"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="-200.12,24.92 -16.66,5.02"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="15.07" priority="3" width="3.03" spreadType="right" shape="-16.66,5.02 -200.12,24.92"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="8.57" priority="1" width="3.03" spreadType="right" shape="-102.29,-211.83 16.66,-5.02"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="8.57" priority="1" width="3.03" spreadType="right" shape="16.66,-5.02 -102.29,-211.83"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="8.57" priority="1" width="3.03" spreadType="right" shape="-29.42,216.49 -16.66,5.02"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="8.57" priority="1" width="3.03" spreadType="right" shape="-16.66,5.02 -29.42,216.49"/>
</edges>
