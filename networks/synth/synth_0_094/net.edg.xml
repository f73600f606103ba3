<!-- netgen synth synth_0_094: layout staggered, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="14.77" priority="3" width="3.29" spreadType="right" shape="96.99,-177.08 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.77" priority="3" width="3.29" spreadType="right" shape="0.00,0.00 96.99,-177.08"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="3" speed="10.52" priority="1" width="3.57" spreadType="right" shape="211.03,38.70 0.97,-4.69"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="3" speed="10.52" priority="1" width="3.57" spreadType="right" shape="2.04,-9.90 212.11,33.49"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="15.53" priority="3" width="3.31" spreadType="center" shape="-0.00,0.00 -151.57,256.81"/>
    <edge id="A3_in" from="A3" to="C" numLanes="4" speed="11.65" priority="1" width="3.01" spreadType="right" shape="-261.18,-94.35 -2.72,6.94"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="11.65" priority="1" width="3.01" spreadType="right" shape="-2.72,6.94 -261.18,-94.35"/>
</edges>
