<!-- netgen synth synth_0_030: layout t, control right_before_left -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="16.09" priority="3" width="3.51" spreadType="right" shape="47.75,-256.39 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="16.09" priority="3" width="3.51" spreadType="right" shape="0.00,0.00 47.75,-256.39"/>
    <edge id="A1_in" from="A1" to="C" numLanes="3" speed="14.19" priority="3" width="3.56" spreadType="right" shape="-64.71,184.58 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="14.19" priority="3" width="3.56" spreadType="right" shape="-0.00,0.00 -64.71,184.58"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="13.37" priority="1" width="3.12" spreadType="right" shape="-249.34,49.46 -0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="13.37" priority="1" width="3.12" spreadType="right" shape="-0.00,0.00 -249.34,49.46"/>
</edges>
