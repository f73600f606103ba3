<!-- netgen synth roundabout_0_006: roundabout, nodes B1d,B1m,B2d,B2m,R0,R1,R2 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.74" priority="3" width="3.14" spreadType="center" shape="-27.67,11.41 -29.16,6.76 -29.87,1.94 -29.79,-2.94 -28.91,-7.74 -27.27,-12.33 -24.91,-16.60 -21.88,-20.42"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.74" priority="3" width="3.14" spreadType="center" shape="-21.88,-20.42 -18.04,-23.88 -13.66,-26.63 -8.88,-28.58 -3.83,-29.68 1.33,-29.90 6.45,-29.23 11.38,-27.68 15.98,-25.31 20.09,-22.19 23.61,-18.40 26.42,-14.07 28.45,-9.31 29.62,-4.28"/>
    <edge id="ring2" from="R2" to="R0" numLanes="1" speed="7.74" priority="3" width="3.14" spreadType="center" shape="29.62,-4.28 29.92,0.80 29.35,5.86 27.94,10.74 25.71,15.32 22.74,19.46 19.12,23.03 14.94,25.93 10.33,28.09 5.42,29.44 0.36,29.93 -4.72,29.56 -9.66,28.33 -14.32,26.28 -18.56,23.48 -22.27,19.99 -25.34,15.93 -27.67,11.41"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-199.47,58.22 -27.67,11.41"/>
    <edge id="A0_out0" from="R0" to="B2m" numLanes="2" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-27.67,11.41 -61.44,20.61"/>
    <edge id="A0_out" from="B2m" to="A0" numLanes="2" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-61.44,20.61 -199.47,58.22"/>
    <edge id="A1_in" from="A1" to="B1d" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-97.58,-182.27 -36.71,-52.13"/>
    <edge id="A1_in2" from="B1d" to="R1" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-36.71,-52.13 -21.88,-20.42"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="12.59" priority="1" width="3.14" spreadType="right" shape="-21.88,-20.42 -97.58,-182.27"/>
    <edge id="A2_in" from="A2" to="B2d" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="183.40,-79.76 61.04,-19.70"/>
    <edge id="A2_in2" from="B2d" to="R2" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="61.04,-19.70 29.62,-4.28"/>
    <edge id="A2_out0" from="R2" to="B1m" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="29.62,-4.28 61.04,-19.70"/>
    <edge id="A2_out" from="B1m" to="A2" numLanes="1" speed="12.59" priority="1" width="3.14" spreadType="right" shape="61.04,-19.70 183.40,-79.76"/>
    <edge id="bypass1" from="B1d" to="B1m" numLanes="1" speed="8.81" priority="2" width="3.14" spreadType="center" shape="-36.71,-52.13 18.59,-54.87 61.04,-19.70"/>
    <edge id="bypass2" from="B2d" to="B2m" numLanes="1" speed="8.81" priority="2" width="3.14" spreadType="center" shape="61.04,-19.70 -23.28,53.05 -61.44,20.61"/>
    <roundabout nodes="R0 R1 R2" edges="ring0 ring1 ring2"/>
</edges>
