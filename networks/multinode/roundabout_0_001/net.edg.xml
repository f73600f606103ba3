<!-- netgen synth roundabout_0_001: roundabout, nodes R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="6.88" priority="3" width="3.14" spreadType="center" shape="-13.10,19.70 -16.30,17.15 -19.01,14.09 -21.15,10.61 -22.66,6.81 -23.49,2.81 -23.62,-1.28"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="6.88" priority="3" width="3.14" spreadType="center" shape="-23.62,-1.28 -23.09,-5.14 -21.94,-8.86 -20.18,-12.34 -17.89,-15.48 -15.10,-18.21 -11.91,-20.44 -8.39,-22.12 -4.65,-23.20 -0.77,-23.64 3.12,-23.45 6.92,-22.62 10.54,-21.18 13.88,-19.16 16.83,-16.62 19.33,-13.63 21.31,-10.27"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="6.88" priority="3" width="3.14" spreadType="center" shape="21.31,-10.27 22.77,-6.43 23.54,-2.40 23.60,1.71 22.94,5.76 21.60,9.64 19.61,13.23 17.03,16.42 13.93,19.12 10.41,21.24 6.58,22.72 2.55,23.52 -1.55,23.61 -5.61,22.98 -9.50,21.67 -13.10,19.70"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.98" priority="1" width="3.14" spreadType="right" shape="-188.37,207.18 -13.10,19.70"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.98" priority="1" width="3.14" spreadType="right" shape="-13.10,19.70 -188.37,207.18"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="11.98" priority="1" width="3.14" spreadType="right" shape="-202.02,42.60 -23.62,-1.28"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="11.98" priority="1" width="3.14" spreadType="right" shape="-23.62,-1.28 -202.02,42.60"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.98" priority="1" width="3.14" spreadType="right" shape="217.96,-154.88 21.31,-10.27"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="11.98" priority="1" width="3.14" spreadType="right" shape="21.31,-10.27 217.96,-154.88"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
