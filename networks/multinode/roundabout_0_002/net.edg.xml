<!-- netgen synth roundabout_0_002: roundabout, nodes B0d,B0m,R0,R1,R2,R3,R4 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.00" priority="3" width="3.24" spreadType="center" shape="13.02,11.71 10.86,13.73 8.40,15.37 5.69,16.56 2.82,17.28 -0.13,17.51 -3.08,17.24 -5.94,16.47 -8.63,15.24 -11.07,13.57 -13.20,11.51"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.00" priority="3" width="3.24" spreadType="center" shape="-13.20,11.51 -14.97,9.09 -16.30,6.41 -17.15,3.53 -17.50,0.56 -17.34,-2.44 -16.67,-5.36 -15.51,-8.12"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="6.00" priority="3" width="3.24" spreadType="center" shape="-15.51,-8.12 -13.94,-10.60 -11.97,-12.78 -9.67,-14.60 -7.09,-16.01 -4.32,-16.97 -1.42,-17.45 1.51,-17.45 4.41,-16.95 7.18,-15.97"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="6.00" priority="3" width="3.24" spreadType="center" shape="7.18,-15.97 9.54,-14.68 11.68,-13.05 13.54,-11.11 15.08,-8.90 16.26,-6.49 17.07,-3.92"/>
    <edge id="ring4" from="R4" to="R0" numLanes="1" speed="6.00" priority="3" width="3.24" spreadType="center" shape="17.07,-3.92 17.47,-1.16 17.43,1.63 16.95,4.39 16.04,7.03 14.72,9.49 13.02,11.71"/>
    <edge id="A0_in" from="A0" to="B0d" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="142.25,125.20 39.32,34.80"/>
    <edge id="A0_in2" from="B0d" to="R0" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="39.32,34.80 13.02,11.71"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.12" priority="1" width="3.24" spreadType="right" shape="13.02,11.71 142.25,125.20"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="-206.66,129.79 -13.20,11.51"/>
    <edge id="A1_out0" from="R1" to="B0m" numLanes="2" speed="11.12" priority="1" width="3.24" spreadType="right" shape="-13.20,11.51 -43.06,29.77"/>
    <edge id="A1_out" from="B0m" to="A1" numLanes="2" speed="11.12" priority="1" width="3.24" spreadType="right" shape="-43.06,29.77 -206.66,129.79"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="-201.21,-94.02 -15.51,-8.12"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="-15.51,-8.12 -201.21,-94.02"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="28.56,-202.31 7.18,-15.97"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="7.18,-15.97 28.56,-202.31"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="11.12" priority="1" width="3.24" spreadType="right" shape="262.70,-39.59 17.07,-3.92"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="11.12" priority="1" width="3.24" spreadType="right" shape="17.07,-3.92 262.70,-39.59"/>
    <edge id="bypass0" from="B0d" to="B0m" numLanes="1" speed="7.78" priority="2" width="3.24" spreadType="center" shape="39.32,34.80 -2.63,45.43 -43.06,29.77"/>
    <roundabout nodes="R0 R1 R2 R3 R4" edges="ring0 ring1 ring2 ring3 ring4"/>
</edges>
