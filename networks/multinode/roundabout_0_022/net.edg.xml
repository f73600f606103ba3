<!-- netgen synth roundabout_0_022: roundabout, nodes B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.00" priority="3" width="3.55" spreadType="center" shape="13.50,6.41 12.28,8.52 10.72,10.41 8.88,12.02 6.80,13.31 4.54,14.24 2.15,14.79"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.00" priority="3" width="3.55" spreadType="center" shape="2.15,14.79 -0.36,14.94 -2.86,14.67 -5.27,13.98 -7.54,12.90 -9.60,11.45 -11.39,9.68 -12.85,7.64 -13.95,5.37"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.00" priority="3" width="3.55" spreadType="center" shape="-13.95,5.37 -14.62,3.10 -14.93,0.75 -14.86,-1.62 -14.42,-3.94 -13.61,-6.17 -12.46,-8.25 -11.00,-10.11 -9.27,-11.73 -7.30,-13.04 -5.14,-14.03 -2.86,-14.67"/>
    <edge id="ring3" from="R3" to="R0" numLanes="2" speed="6.00" priority="3" width="3.55" spreadType="center" shape="-2.86,-14.67 -0.34,-14.94 2.19,-14.78 4.65,-14.20 6.99,-13.21 9.12,-11.84 10.99,-10.13 12.54,-8.13 13.73,-5.90 14.53,-3.49 14.91,-0.99 14.87,1.55 14.39,4.04 13.50,6.41"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="2" speed="11.82" priority="1" width="3.55" spreadType="right" shape="196.77,176.32 13.50,6.41"/>
    <edge id="A0_out0" from="R0" to="B3m" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="13.50,6.41 39.17,30.20"/>
    <edge id="A0_out" from="B3m" to="A0" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="39.17,30.20 196.77,176.32"/>
    <edge id="A1_in" from="A1" to="B1d" numLanes="2" speed="11.82" priority="1" width="3.55" spreadType="right" shape="107.71,250.07 16.48,46.72"/>
    <edge id="A1_in2" from="B1d" to="R1" numLanes="2" speed="11.82" priority="1" width="3.55" spreadType="right" shape="16.48,46.72 2.15,14.79"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="2.15,14.79 107.71,250.07"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-174.02,65.96 -13.95,5.37"/>
    <edge id="A2_out0" from="R2" to="B1m" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-13.95,5.37 -46.68,17.76"/>
    <edge id="A2_out" from="B1m" to="A2" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-46.68,17.76 -174.02,65.96"/>
    <edge id="A3_in" from="A3" to="B3d" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-119.00,-178.40 -23.11,-43.22"/>
    <edge id="A3_in2" from="B3d" to="R3" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-23.11,-43.22 -2.86,-14.67"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.82" priority="1" width="3.55" spreadType="right" shape="-2.86,-14.67 -119.00,-178.40"/>
    <edge id="bypass1" from="B1d" to="B1m" numLanes="1" speed="8.27" priority="2" width="3.55" spreadType="center" shape="16.48,46.72 -18.21,38.89 -46.68,17.76"/>
    <edge id="bypass3" from="B3d" to="B3m" numLanes="1" speed="8.27" priority="2" width="3.55" spreadType="center" shape="-23.11,-43.22 33.37,-27.04 39.17,30.20"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
