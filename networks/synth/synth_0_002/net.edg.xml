<!-- netgen synth synth_0_002: layout fork, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="16.30" priority="3" width="3.52" spreadType="center" shape="-165.80,116.61 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="3" speed="12.81" priority="1" width="3.15" spreadType="center" shape="0.00,0.00 59.93,-224.13"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="14.12" priority="3" width="3.02" spreadType="center" shape="0.00,0.00 181.55,-127.07"/>
</edges>
