<!-- netgen synth synth_0_066: layout fork, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="16.51" priority="3" width="3.28" spreadType="center" shape="-245.31,-170.24 0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="15.65" priority="3" width="3.38" spreadType="center" shape="0.00,0.00 216.23,100.87"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="10.49" priority="1" width="3.09" spreadType="center" shape="0.00,0.00 129.89,229.95"/>
</edges>
