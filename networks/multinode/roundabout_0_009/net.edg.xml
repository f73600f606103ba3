<!-- netgen synth roundabout_0_009: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="17.57,31.46 12.01,33.98 6.10,35.52 0.02,36.04 -6.06,35.52 -11.97,33.99 -17.54,31.48 -22.60,28.07"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="-22.60,28.07 -27.02,23.84 -30.66,18.93 -33.42,13.47 -35.22,7.63 -36.00,1.56 -35.75,-4.55"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="-35.75,-4.55 -34.45,-10.57 -32.14,-16.29 -28.90,-21.53 -24.81,-26.14 -19.99,-29.99 -14.58,-32.95 -8.76,-34.96"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="-8.76,-34.96 -2.83,-35.92 3.17,-35.90 9.08,-34.87 14.75,-32.88"/>
    <edge id="ring4" from="R4" to="R5" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="14.75,-32.88 19.86,-30.07 24.45,-26.47 28.40,-22.18 31.61,-17.31 33.99,-11.98 35.47,-6.34 36.03,-0.53"/>
    <edge id="ring5" from="R5" to="R0" numLanes="1" speed="8.49" priority="3" width="3.41" spreadType="center" shape="36.03,-0.53 35.69,5.00 34.50,10.40 32.50,15.56 29.74,20.36 26.27,24.67 22.18,28.40 17.57,31.46"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="159.36,214.15 17.57,31.46"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="17.57,31.46 159.36,214.15"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="-233.03,135.40 -22.60,28.07"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="-22.60,28.07 -233.03,135.40"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="-224.44,-29.60 -35.75,-4.55"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="-35.75,-4.55 -224.44,-29.60"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="35.15,-266.35 -8.76,-34.96"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="-8.76,-34.96 35.15,-266.35"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="45.98,-230.55 14.75,-32.88"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="14.75,-32.88 45.98,-230.55"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="227.62,-38.90 36.03,-0.53"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="1" speed="11.29" priority="1" width="3.41" spreadType="right" shape="36.03,-0.53 227.62,-38.90"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
