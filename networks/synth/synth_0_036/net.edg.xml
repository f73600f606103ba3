<!-- netgen synth synth_0_036: layout staggered, control traffic_light -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="16.20" priority="3" width="3.07" spreadType="right" shape="-277.62,-57.95 0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="16.20" priority="3" width="3.07" spreadType="right" shape="0.00,-0.00 -277.62,-57.95"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="4" speed="11.51" priority="1" width="3.13" spreadType="right" shape="-23.07,-202.49 -6.42,0.53"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="2" speed="11.51" priority="1" width="3.13" spreadType="right" shape="-10.46,0.86 -27.12,-202.16"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="14.97" priority="3" width="3.15" spreadType="right" shape="282.51,90.32 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="14.97" priority="3" width="3.15" spreadType="right" shape="0.00,0.00 282.51,90.32"/>
    <edge id="A3_in" from="A3" to="C" numLanes="1" speed="11.03" priority="1" width="3.17" spreadType="center" shape="57.46,230.39 8.29,-1.76"/>
</edges>
