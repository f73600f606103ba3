<!-- netgen synth roundabout_0_016: roundabout, nodes B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.28" priority="3" width="3.50" spreadType="center" shape="14.73,13.08 12.26,15.42 9.42,17.30 6.30,18.66 2.99,19.47 -0.41,19.69 -3.79,19.33 -7.06,18.38 -10.12,16.89 -12.88,14.90 -15.25,12.46 -17.17,9.64 -18.58,6.54 -19.43,3.25 -19.69,-0.15"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.28" priority="3" width="3.50" spreadType="center" shape="-19.69,-0.15 -19.39,-3.43 -18.55,-6.61 -17.19,-9.61 -15.35,-12.34 -13.07,-14.73 -10.44,-16.70 -7.51,-18.21"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="6.28" priority="3" width="3.50" spreadType="center" shape="-7.51,-18.21 -4.51,-19.17 -1.40,-19.65 1.75,-19.62 4.86,-19.09 7.84,-18.07 10.62,-16.59 13.13,-14.68 15.30,-12.40 17.08,-9.81 18.43,-6.96"/>
    <edge id="ring3" from="R3" to="R0" numLanes="1" speed="6.28" priority="3" width="3.50" spreadType="center" shape="18.43,-6.96 19.28,-4.02 19.67,-0.99 19.59,2.06 19.03,5.07 18.02,7.95 16.57,10.64 14.73,13.08"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="135.91,206.96 14.73,13.08"/>
    <edge id="A0_out0" from="R0" to="B3m" numLanes="2" speed="11.33" priority="1" width="3.50" spreadType="right" shape="14.73,13.08 33.28,42.76"/>
    <edge id="A0_out" from="B3m" to="A0" numLanes="2" speed="11.33" priority="1" width="3.50" spreadType="right" shape="33.28,42.76 135.91,206.96"/>
    <edge id="A1_in" from="A1" to="B1d" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-207.97,48.85 -53.57,8.67"/>
    <edge id="A1_in2" from="B1d" to="R1" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-53.57,8.67 -19.69,-0.15"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-19.69,-0.15 -207.97,48.85"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-142.37,-174.69 -7.51,-18.21"/>
    <edge id="A2_out0" from="R2" to="B1m" numLanes="2" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-7.51,-18.21 -30.36,-44.72"/>
    <edge id="A2_out" from="B1m" to="A2" numLanes="2" speed="11.33" priority="1" width="3.50" spreadType="right" shape="-30.36,-44.72 -142.37,-174.69"/>
    <edge id="A3_in" from="A3" to="B3d" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="199.62,-183.82 43.47,-31.40"/>
    <edge id="A3_in2" from="B3d" to="R3" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="43.47,-31.40 18.43,-6.96"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.33" priority="1" width="3.50" spreadType="right" shape="18.43,-6.96 199.62,-183.82"/>
    <edge id="bypass1" from="B1d" to="B1m" numLanes="1" speed="7.93" priority="2" width="3.50" spreadType="center" shape="-53.57,8.67 -43.82,-18.83 -30.36,-44.72"/>
    <edge id="bypass3" from="B3d" to="B3m" numLanes="1" speed="7.93" priority="2" width="3.50" spreadType="center" shape="43.47,-31.40 47.18,6.98 33.28,42.76"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
