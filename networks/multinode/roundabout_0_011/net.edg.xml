<!-- netgen synth roundabout_0_011: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="37.40,8.35 35.64,14.09 33.00,19.48 29.56,24.39 25.39,28.70 20.60,32.31 15.30,35.13"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="15.30,35.13 9.70,37.07 3.87,38.12 -2.06,38.26 -7.94,37.49 -13.62,35.82 -18.98,33.29"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="-18.98,33.29 -24.44,29.52 -29.16,24.86 -33.01,19.46 -35.87,13.48 -37.66,7.09"/>
    <edge id="ring3" from="R3" to="R4" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="-37.66,7.09 -38.31,1.07 -38.00,-4.98 -36.74,-10.90 -34.56,-16.55 -31.52,-21.79 -27.69,-26.49 -23.17,-30.52 -18.08,-33.79 -12.53,-36.21"/>
    <edge id="ring4" from="R4" to="R5" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="-12.53,-36.21 -7.00,-37.68 -1.32,-38.30 4.39,-38.07 10.00,-36.99 15.39,-35.09"/>
    <edge id="ring5" from="R5" to="R0" numLanes="1" speed="8.75" priority="3" width="3.24" spreadType="center" shape="15.39,-35.09 21.17,-31.94 26.33,-27.84 30.71,-22.92 34.18,-17.32 36.64,-11.21 38.02,-4.76 38.28,1.82 37.40,8.35"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="215.73,78.68 37.40,8.35"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="37.40,8.35 215.73,78.68"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="114.57,193.76 15.30,35.13"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="15.30,35.13 114.57,193.76"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-56.77,221.10 -18.98,33.29"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-18.98,33.29 -56.77,221.10"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-188.55,87.97 -37.66,7.09"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-37.66,7.09 -188.55,87.97"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-126.63,-183.86 -12.53,-36.21"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="12.64" priority="1" width="3.24" spreadType="right" shape="-12.53,-36.21 -126.63,-183.86"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="12.64" priority="1" width="3.24" spreadType="right" shape="134.24,-186.65 15.39,-35.09"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="2" speed="12.64" priority="1" width="3.24" spreadType="right" shape="15.39,-35.09 134.24,-186.65"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
