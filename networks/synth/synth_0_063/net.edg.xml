<!-- netgen synth synth_0_063: layout cross, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="9.26" priority="1" width="3.30" spreadType="right" shape="178.60,-184.94 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="9.26" priority="1" width="3.30" spreadType="right" shape="0.00,0.00 178.60,-184.94"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="15.38" priority="3" width="3.43" spreadType="right" shape="72.16,206.98 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="15.38" priority="3" width="3.43" spreadType="right" shape="0.00,0.00 72.16,206.98"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="8.92" priority="1" width="3.21" spreadType="right" shape="-289.17,74.84 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="8.92" priority="1" width="3.21" spreadType="right" shape="-0.00,0.00 -289.17,74.84"/>
    <edge id="A3_in" from="A3" to="C" numLanes="1" speed="15.46" priority="3" width="3.29" spreadType="right" shape="-117.23,-232.18 0.00,-0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="1" speed="15.46" priority="3" width="3.29" spreadType="right" shape="0.00,-0.00 -117.23,-232.18"/>
</edges>
