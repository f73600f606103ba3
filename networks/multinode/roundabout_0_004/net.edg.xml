<!-- netgen synth roundabout_0_004: roundabout, nodes B0d,B0m,B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.81" priority="3" width="3.14" spreadType="center" shape="-1.47,23.17 -5.20,22.63 -8.80,21.49 -12.16,19.78 -15.20,17.55 -17.84,14.86 -20.01,11.77 -21.66,8.38 -22.73,4.76 -23.20,1.02 -23.06,-2.75 -22.31,-6.44 -20.97,-9.97 -19.08,-13.23 -16.69,-16.15"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.81" priority="3" width="3.14" spreadType="center" shape="-16.69,-16.15 -14.01,-18.52 -11.00,-20.45 -7.73,-21.90 -4.28,-22.82 -0.72,-23.21"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.81" priority="3" width="3.14" spreadType="center" shape="-0.72,-23.21 3.12,-23.01 6.87,-22.18 10.43,-20.75 13.71,-18.74 16.62,-16.22 19.06,-13.26 20.99,-9.93"/>
    <edge id="ring3" from="R3" to="R0" numLanes="2" speed="6.81" priority="3" width="3.14" spreadType="center" shape="20.99,-9.93 22.39,-6.17 23.11,-2.23 23.15,1.79 22.50,5.75 21.17,9.53 19.22,13.04 16.69,16.15 13.66,18.78 10.22,20.85 6.48,22.30 2.54,23.08 -1.47,23.17"/>
    <edge id="A0_in" from="A0" to="B0d" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="64.94,236.16 8.95,56.59"/>
    <edge id="A0_in2" from="B0d" to="R0" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="8.95,56.59 -1.47,23.17"/>
    <edge id="A0_out0" from="R0" to="B3m" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-1.47,23.17 8.95,56.59"/>
    <edge id="A0_out" from="B3m" to="A0" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="8.95,56.59 64.94,236.16"/>
    <edge id="A1_in" from="A1" to="B1d" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-226.58,-91.32 -49.64,-27.95"/>
    <edge id="A1_in2" from="B1d" to="R1" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-49.64,-27.95 -16.69,-16.15"/>
    <edge id="A1_out0" from="R1" to="B0m" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-16.69,-16.15 -49.64,-27.95"/>
    <edge id="A1_out" from="B0m" to="A1" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-49.64,-27.95 -226.58,-91.32"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-4.93,-235.55 -0.72,-23.21"/>
    <edge id="A2_out0" from="R2" to="B1m" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-0.72,-23.21 -1.41,-58.20"/>
    <edge id="A2_out" from="B1m" to="A2" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="-1.41,-58.20 -4.93,-235.55"/>
    <edge id="A3_in" from="A3" to="B3d" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="276.58,-35.77 55.81,-13.45"/>
    <edge id="A3_in2" from="B3d" to="R3" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="55.81,-13.45 20.99,-9.93"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="13.55" priority="1" width="3.14" spreadType="right" shape="20.99,-9.93 276.58,-35.77"/>
    <edge id="bypass0" from="B0d" to="B0m" numLanes="1" speed="9.49" priority="2" width="3.14" spreadType="center" shape="8.95,56.59 -41.89,29.48 -49.64,-27.95"/>
    <edge id="bypass1" from="B1d" to="B1m" numLanes="1" speed="9.49" priority="2" width="3.14" spreadType="center" shape="-49.64,-27.95 -26.11,-44.07 -1.41,-58.20"/>
    <edge id="bypass3" from="B3d" to="B3m" numLanes="1" speed="9.49" priority="2" width="3.14" spreadType="center" shape="55.81,-13.45 42.63,28.40 8.95,56.59"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
