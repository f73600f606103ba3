<!-- netgen synth roundabout_0_012: roundabout, nodes B0d,B0m,B1d,B1m,B3d,B3m,B4d,B4m,R0,R1,R2,R3,R4 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.74" priority="3" width="3.59" spreadType="center" shape="12.33,19.08 9.38,20.69 6.22,21.85 2.93,22.53 -0.43,22.71 -3.78,22.40 -7.05,21.60"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.74" priority="3" width="3.59" spreadType="center" shape="-7.05,21.60 -10.49,20.15 -13.66,18.16 -16.45,15.67 -18.80,12.76 -20.64,9.50 -21.91,5.99 -22.60,2.32 -22.67,-1.42 -22.13,-5.12 -20.99,-8.68 -19.28,-12.01 -17.05,-15.01"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.74" priority="3" width="3.59" spreadType="center" shape="-17.05,-15.01 -14.20,-17.74 -10.92,-19.92 -7.30,-21.51 -3.47,-22.45 0.47,-22.71"/>
    <edge id="ring3" from="R3" to="R4" numLanes="2" speed="6.74" priority="3" width="3.59" spreadType="center" shape="0.47,-22.71 4.04,-22.36 7.51,-21.44 10.80,-19.99 13.81,-18.04 16.48,-15.64"/>
    <edge id="ring4" from="R4" to="R0" numLanes="2" speed="6.74" priority="3" width="3.59" spreadType="center" shape="16.48,-15.64 18.76,-12.82 20.56,-9.67 21.83,-6.28 22.55,-2.73 22.70,0.89 22.27,4.49 21.27,7.97 19.74,11.25 17.70,14.25 15.21,16.88 12.33,19.08"/>
    <edge id="A0_in" from="A0" to="B0d" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="120.11,249.43 27.16,50.78"/>
    <edge id="A0_in2" from="B0d" to="R0" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="27.16,50.78 12.33,19.08"/>
    <edge id="A0_out0" from="R0" to="B4m" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="12.33,19.08 27.16,50.78"/>
    <edge id="A0_out" from="B4m" to="A0" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="27.16,50.78 120.11,249.43"/>
    <edge id="A1_in" from="A1" to="B1d" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-118.24,236.40 -23.14,52.68"/>
    <edge id="A1_in2" from="B1d" to="R1" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-23.14,52.68 -7.05,21.60"/>
    <edge id="A1_out0" from="R1" to="B0m" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-7.05,21.60 -23.14,52.68"/>
    <edge id="A1_out" from="B0m" to="A1" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-23.14,52.68 -118.24,236.40"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-196.84,-143.53 -17.05,-15.01"/>
    <edge id="A2_out0" from="R2" to="B1m" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-17.05,-15.01 -45.53,-35.36"/>
    <edge id="A2_out" from="B1m" to="A2" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="-45.53,-35.36 -196.84,-143.53"/>
    <edge id="A3_in" from="A3" to="B3d" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="98.41,-231.13 15.35,-54.39"/>
    <edge id="A3_in2" from="B3d" to="R3" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="15.35,-54.39 0.47,-22.71"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="12.34" priority="1" width="3.59" spreadType="right" shape="0.47,-22.71 98.41,-231.13"/>
    <edge id="A4_in" from="A4" to="B4d" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="211.83,-97.55 48.76,-29.17"/>
    <edge id="A4_in2" from="B4d" to="R4" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="48.76,-29.17 16.48,-15.64"/>
    <edge id="A4_out0" from="R4" to="B3m" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="16.48,-15.64 48.76,-29.17"/>
    <edge id="A4_out" from="B3m" to="A4" numLanes="2" speed="12.34" priority="1" width="3.59" spreadType="right" shape="48.76,-29.17 211.83,-97.55"/>
    <edge id="bypass0" from="B0d" to="B0m" numLanes="1" speed="8.64" priority="2" width="3.59" spreadType="center" shape="27.16,50.78 1.97,50.68 -23.14,52.68"/>
    <edge id="bypass1" from="B1d" to="B1m" numLanes="1" speed="8.64" priority="2" width="3.59" spreadType="center" shape="-23.14,52.68 -49.18,12.40 -45.53,-35.36"/>
    <edge id="bypass3" from="B3d" to="B3m" numLanes="1" speed="8.64" priority="2" width="3.59" spreadType="center" shape="15.35,-54.39 30.87,-40.24 48.76,-29.17"/>
    <edge id="bypass4" from="B4d" to="B4m" numLanes="1" speed="8.64" priority="2" width="3.59" spreadType="center" shape="48.76,-29.17 48.78,13.89 27.16,50.78"/>
    <roundabout nodes="R0 R1 R2 R3 R4" edges="ring0 ring1 ring2 ring3 ring4"/>
</edges>
