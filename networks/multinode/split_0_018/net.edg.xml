<!-- netgen synth split_0_018: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="11.61,-6.80 -11.61,6.80"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="-11.61,6.80 11.61,-6.80"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="209.90,-122.79 11.61,-6.80"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="11.61,-6.80 209.90,-122.79"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="-182.22,133.46 -11.61,6.80"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="13.58" priority="3" width="3.28" spreadType="right" shape="-11.61,6.80 -182.22,133.46"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="10.93" priority="1" width="3.28" spreadType="right" shape="-70.86,-181.91 11.61,-6.80"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="10.93" priority="1" width="3.28" spreadType="right" shape="11.61,-6.80 -70.86,-181.91"/>
    <edge id="S_in" from="S" to="S2" numLanes="2" speed="10.93" priority="1" width="3.28" spreadType="right" shape="8.52,218.07 -11.61,6.80"/>
    <edge id="S_out" from="S2" to="S" numLanes="2" speed="10.93" priority="1" width="3.28" spreadType="right" shape="-11.61,6.80 8.52,218.07"/>
</edges>
