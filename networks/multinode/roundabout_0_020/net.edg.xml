<!-- netgen synth roundabout_0_020: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="22.51,18.99 19.10,22.41 15.17,25.24 10.84,27.38 6.21,28.78 1.42,29.41"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="1.42,29.41 -2.79,29.31 -6.95,28.61 -10.96,27.33 -14.75,25.49 -18.24,23.12"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="-18.24,23.12 -21.68,19.93 -24.57,16.23 -26.84,12.12 -28.42,7.70 -29.28,3.08 -29.40,-1.61 -28.77,-6.26 -27.41,-10.76"/>
    <edge id="ring3" from="R3" to="R4" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="-27.41,-10.76 -25.51,-14.71 -23.03,-18.34 -20.05,-21.57 -16.62,-24.31 -12.82,-26.51"/>
    <edge id="ring4" from="R4" to="R5" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="-12.82,-26.51 -8.30,-28.25 -3.55,-29.23 1.29,-29.42 6.09,-28.81 10.73,-27.42 15.09,-25.29 19.03,-22.47 22.45,-19.05 25.27,-15.11"/>
    <edge id="ring5" from="R5" to="R0" numLanes="2" speed="7.67" priority="3" width="3.00" spreadType="center" shape="25.27,-15.11 27.30,-11.03 28.68,-6.68 29.37,-2.18 29.35,2.38 28.63,6.88 27.23,11.22 25.17,15.29 22.51,18.99"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="149.48,142.40 22.51,18.99"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="22.51,18.99 149.48,142.40"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="2" speed="14.10" priority="1" width="3.00" spreadType="right" shape="52.58,280.79 1.42,29.41"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="14.10" priority="1" width="3.00" spreadType="right" shape="1.42,29.41 52.58,280.79"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-89.37,258.68 -18.24,23.12"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-18.24,23.12 -89.37,258.68"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-274.01,-22.47 -27.41,-10.76"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-27.41,-10.76 -274.01,-22.47"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="2" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-49.22,-214.73 -12.82,-26.51"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="-12.82,-26.51 -49.22,-214.73"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="211.75,-183.48 25.27,-15.11"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="1" speed="14.10" priority="1" width="3.00" spreadType="right" shape="25.27,-15.11 211.75,-183.48"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
