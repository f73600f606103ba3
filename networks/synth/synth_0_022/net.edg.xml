<!-- netgen synth synth_0_022: layout y, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="1" speed="14.57" priority="3" width="3.25" spreadType="right" shape="209.30,99.16 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.57" priority="3" width="3.25" spreadType="right" shape="0.00,0.00 209.30,99.16"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="16.15" priority="3" width="3.17" spreadType="right" shape="-249.93,101.89 -0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="16.15" priority="3" width="3.17" spreadType="right" shape="-0.00,0.00 -249.93,101.89"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="8.75" priority="1" width="3.30" spreadType="right" shape="-53.85,-270.49 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="3" speed="8.75" priority="1" width="3.30" spreadType="right" shape="0.00,-0.00 -53.85,-270.49"/>
</edges>
