<!-- netgen synth synth_0_038: layout fork, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="13.90" priority="3" width="3.55" spreadType="center" shape="190.84,40.56 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="15.98" priority="3" width="3.48" spreadType="center" shape="0.00,-0.00 -267.53,-44.48"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="10.76" priority="1" width="3.24" spreadType="center" shape="0.00,-0.00 -164.66,-181.28"/>
</edges>
