<!-- netgen synth synth_0_007: layout fork, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="14.41" priority="3" width="3.27" spreadType="center" shape="35.02,-203.41 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="14.61" priority="3" width="3.44" spreadType="center" shape="0.00,0.00 21.65,292.70"/>
    <edge id="A2_out" from="C" to="A2" numLanes="1" speed="11.33" priority="1" width="3.59" spreadType="center" shape="-0.00,0.00 -150.40,174.54"/>
</edges>
