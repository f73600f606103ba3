<!-- netgen synth roundabout_0_018: roundabout, nodes B3d,B3m,R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.00" priority="3" width="3.51" spreadType="center" shape="9.39,10.52 7.58,11.89 5.57,12.95 3.42,13.68 1.18,14.05 -1.09,14.06 -3.33,13.70 -5.48,12.99 -7.50,11.94 -9.31,10.58 -10.89,8.95"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.00" priority="3" width="3.51" spreadType="center" shape="-10.89,8.95 -12.16,7.13 -13.13,5.13 -13.78,3.00 -14.08,0.79 -14.03,-1.43 -13.63,-3.62 -12.89,-5.71 -11.83,-7.67 -10.48,-9.43"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.00" priority="3" width="3.51" spreadType="center" shape="-10.48,-9.43 -8.71,-11.09 -6.68,-12.42 -4.45,-13.38 -2.09,-13.94 0.32,-14.09 2.73,-13.83 5.06,-13.16 7.24,-12.10"/>
    <edge id="ring3" from="R3" to="R0" numLanes="2" speed="6.00" priority="3" width="3.51" spreadType="center" shape="7.24,-12.10 9.19,-10.69 10.87,-8.98 12.23,-7.01 13.24,-4.83 13.87,-2.52 14.10,-0.13 13.92,2.26 13.33,4.59 12.36,6.78 11.03,8.78 9.39,10.52"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="181.00,188.05 9.39,10.52"/>
    <edge id="A0_out0" from="R0" to="B3m" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="9.39,10.52 33.71,35.68"/>
    <edge id="A0_out" from="B3m" to="A0" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="33.71,35.68 181.00,188.05"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="12.11" priority="1" width="3.51" spreadType="right" shape="-127.84,197.37 -10.89,8.95"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="-10.89,8.95 -127.84,197.37"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="12.11" priority="1" width="3.51" spreadType="right" shape="-205.59,-75.73 -10.48,-9.43"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="-10.48,-9.43 -205.59,-75.73"/>
    <edge id="A3_in" from="A3" to="B3d" numLanes="1" speed="12.11" priority="1" width="3.51" spreadType="right" shape="168.64,-159.63 33.08,-35.71"/>
    <edge id="A3_in2" from="B3d" to="R3" numLanes="1" speed="12.11" priority="1" width="3.51" spreadType="right" shape="33.08,-35.71 7.24,-12.10"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="2" speed="12.11" priority="1" width="3.51" spreadType="right" shape="7.24,-12.10 168.64,-159.63"/>
    <edge id="bypass3" from="B3d" to="B3m" numLanes="1" speed="8.48" priority="2" width="3.51" spreadType="center" shape="33.08,-35.71 42.10,-0.02 33.71,35.68"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
