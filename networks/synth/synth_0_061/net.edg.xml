<!-- netgen synth synth_0_061: layout y, control traffic_light -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="9.16" priority="1" width="3.11" spreadType="right" shape="-281.02,-83.99 0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="9.16" priority="1" width="3.11" spreadType="right" shape="0.00,-0.00 -281.02,-83.99"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="14.52" priority="3" width="3.49" spreadType="right" shape="102.36,-263.09 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="3" speed="14.52" priority="3" width="3.49" spreadType="right" shape="0.00,0.00 102.36,-263.09"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="14.14" priority="3" width="3.44" spreadType="center" shape="0.00,0.00 66.97,284.63"/>
</edges>
