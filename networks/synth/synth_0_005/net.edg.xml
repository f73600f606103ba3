<!-- netgen synth synth_0_005: layout y, control right_before_left -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="15.95" priority="3" width="3.06" spreadType="right" shape="-280.59,-63.54 0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="1" speed="15.95" priority="3" width="3.06" spreadType="right" shape="0.00,-0.00 -280.59,-63.54"/>
    <edge id="A1_in" from="A1i" to="C" numLanes="2" speed="11.25" priority="1" width="3.03" spreadType="right" shape="182.68,-210.23 1.32,1.14"/>
    <edge id="A1_out" from="C" to="A1o" numLanes="1" speed="11.25" priority="1" width="3.03" spreadType="right" shape="-1.32,-1.14 180.03,-212.50"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="16.20" priority="3" width="3.37" spreadType="right" shape="125.15,209.11 0.00,0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="16.20" priority="3" width="3.37" spreadType="right" shape="0.00,0.00 125.15,209.11"/>
</edges>
