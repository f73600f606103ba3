<!-- netgen synth roundabout_0_005: roundabout, nodes R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="1" speed="7.48" priority="3" width="3.41" spreadType="center" shape="22.07,17.23 18.93,20.63 15.28,23.47 11.21,25.66 6.83,27.16 2.27,27.91 -2.36,27.90 -6.92,27.13 -11.29,25.63 -15.35,23.42 -19.00,20.57 -22.13,17.16 -24.65,13.29 -26.50,9.05"/>
    <edge id="ring1" from="R1" to="R2" numLanes="1" speed="7.48" priority="3" width="3.41" spreadType="center" shape="-26.50,9.05 -27.51,5.22 -27.97,1.29 -27.88,-2.66 -27.22,-6.56 -26.03,-10.33"/>
    <edge id="ring2" from="R2" to="R3" numLanes="1" speed="7.48" priority="3" width="3.41" spreadType="center" shape="-26.03,-10.33 -23.92,-14.56 -21.14,-18.37 -17.75,-21.66 -13.87,-24.33 -9.58,-26.31 -5.03,-27.55"/>
    <edge id="ring3" from="R3" to="R0" numLanes="1" speed="7.48" priority="3" width="3.41" spreadType="center" shape="-5.03,-27.55 -0.23,-28.00 4.58,-27.63 9.25,-26.43 13.65,-24.45 17.64,-21.74 21.11,-18.39 23.96,-14.50 26.09,-10.17 27.45,-5.55 27.99,-0.75 27.71,4.06 26.60,8.76 24.70,13.19 22.07,17.23"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="183.57,127.55 22.07,17.23"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.78" priority="1" width="3.41" spreadType="right" shape="22.07,17.23 183.57,127.55"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-200.86,134.77 -26.50,9.05"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-26.50,9.05 -200.86,134.77"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-246.00,-10.42 -26.03,-10.33"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-26.03,-10.33 -246.00,-10.42"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-67.84,-227.97 -5.03,-27.55"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.78" priority="1" width="3.41" spreadType="right" shape="-5.03,-27.55 -67.84,-227.97"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
