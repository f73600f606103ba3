<!-- netgen synth roundabout_0_003: roundabout, nodes B2d,B2m,R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="23.39,8.42 21.61,12.29 19.20,15.79 16.23,18.84 12.77,21.33 8.95,23.20 4.86,24.38 0.63,24.85"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="0.63,24.85 -2.87,24.70 -6.31,24.05 -9.63,22.92 -12.75,21.34 -15.63,19.34"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="-15.63,19.34 -18.51,16.60 -20.92,13.44 -22.79,9.93 -24.08,6.18 -24.76,2.26 -24.80,-1.71 -24.21,-5.64 -23.00,-9.43"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="-23.00,-9.43 -21.09,-13.16 -18.58,-16.52 -15.54,-19.41 -12.06,-21.74"/>
    <edge id="ring4" from="R4" to="R5" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="-12.06,-21.74 -8.11,-23.50 -3.91,-24.55 0.40,-24.86 4.70,-24.41 8.85,-23.23 12.74,-21.35 16.25,-18.82 19.26,-15.72"/>
    <edge id="ring5" from="R5" to="R0" numLanes="1" speed="7.05" priority="3" width="3.22" spreadType="center" shape="19.26,-15.72 21.66,-12.20 23.43,-8.32 24.51,-4.20 24.86,0.05 24.49,4.30 23.39,8.42"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="203.03,-7.77 23.39,8.42"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="23.39,8.42 203.03,-7.77"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="53.42,233.88 0.63,24.85"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="13.78" priority="1" width="3.22" spreadType="right" shape="0.63,24.85 53.42,233.88"/>
    <edge id="A2_in" from="A2" to="B2d" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-80.94,178.56 -28.91,51.72"/>
    <edge id="A2_in2" from="B2d" to="R2" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-28.91,51.72 -15.63,19.34"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-15.63,19.34 -80.94,178.56"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-188.08,-102.86 -23.00,-9.43"/>
    <edge id="A3_out0" from="R3" to="B2m" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-23.00,-9.43 -53.46,-26.67"/>
    <edge id="A3_out" from="B2m" to="A3" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-53.46,-26.67 -188.08,-102.86"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-193.54,-167.61 -12.06,-21.74"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="-12.06,-21.74 -193.54,-167.61"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="131.91,-220.92 19.26,-15.72"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="1" speed="13.78" priority="1" width="3.22" spreadType="right" shape="19.26,-15.72 131.91,-220.92"/>
    <edge id="bypass2" from="B2d" to="B2m" numLanes="1" speed="9.65" priority="2" width="3.22" spreadType="center" shape="-28.91,51.72 -50.57,15.38 -53.46,-26.67"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
