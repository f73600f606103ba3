<!-- netgen synth synth_0_091: layout irregular, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="15.70" priority="3" width="3.02" spreadType="right" shape="46.84,-279.00 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="15.70" priority="3" width="3.02" spreadType="right" shape="0.00,0.00 46.84,-279.00"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="11.43" priority="1" width="3.23" spreadType="right" shape="217.27,-162.48 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="11.43" priority="1" width="3.23" spreadType="right" shape="0.00,0.00 217.27,-162.48"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="4" speed="10.71" priority="1" width="3.29" spreadType="right" shape="167.32,230.11 -2.11,1.56"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="1" speed="10.71" priority="1" width="3.29" spreadType="right" shape="2.11,-1.56 171.54,226.99"/>
    <edge id="A3_in" from="A3" to="C" numLanes="1" speed="14.48" priority="3" width="3.50" spreadType="right" shape="-92.23,210.81 -0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="14.48" priority="3" width="3.50" spreadType="right" shape="-0.00,0.00 -92.23,210.81"/>
    <edge id="A4_in" from="A4i" to="C" numLanes="1" speed="13.59" priority="1" width="3.30" spreadType="right" shape="-275.81,-39.35 0.17,-1.20"/>
    <edge id="A4_out" from="C" to="A4o" numLanes="1" speed="13.59" priority="1" width="3.30" spreadType="right" shape="-0.17,1.20 -276.14,-36.94"/>
</edges>
