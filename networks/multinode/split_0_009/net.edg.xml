<!-- netgen synth split_0_009: staggered, nodes S1,S2 -->
<edges>
    <edge id="mid_ab" from="S1" to="S2" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="-16.66,0.51 16.66,-0.51"/>
    <edge id="mid_ba" from="S2" to="S1" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="16.66,-0.51 -16.66,0.51"/>
    <edge id="W_in" from="W" to="S1" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="-243.81,-51.01 -16.66,0.51"/>
    <edge id="W_out" from="S1" to="W" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="-16.66,0.51 -243.81,-51.01"/>
    <edge id="E_in" from="E" to="S2" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="224.69,19.12 16.66,-0.51"/>
    <edge id="E_out" from="S2" to="E" numLanes="2" speed="12.20" priority="3" width="3.22" spreadType="right" shape="16.66,-0.51 224.69,19.12"/>
    <edge id="N_in" from="N" to="S1" numLanes="1" speed="11.99" priority="1" width="3.22" spreadType="right" shape="-104.96,234.25 -16.66,0.51"/>
    <edge id="N_out" from="S1" to="N" numLanes="1" speed="11.99" priority="1" width="3.22" spreadType="right" shape="-16.66,0.51 -104.96,234.25"/>
    <edge id="S_in" from="S" to="S2" numLanes="1" speed="11.99" priority="1" width="3.22" spreadType="right" shape="-10.02,-177.07 16.66,-0.51"/>
    <edge id="S_out" from="S2" to="S" numLanes="1" speed="11.99" priority="1" width="3.22" spreadType="right" shape="16.66,-0.51 -10.02,-177.07"/>
</edges>
