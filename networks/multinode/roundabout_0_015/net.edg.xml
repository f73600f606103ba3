<!-- netgen synth roundabout_0_015: roundabout, nodes R0,R1,R2,R3 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.54" priority="3" width="3.46" spreadType="center" shape="17.32,12.51 14.94,15.28 12.12,17.60 8.94,19.41 5.50,20.65 1.90,21.28 -1.76,21.30"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.54" priority="3" width="3.46" spreadType="center" shape="-1.76,21.30 -5.01,20.77 -8.14,19.76 -11.08,18.27 -13.76,16.35 -16.11,14.04 -18.07,11.40 -19.61,8.49 -20.68,5.37"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.54" priority="3" width="3.46" spreadType="center" shape="-20.68,5.37 -21.30,1.74 -21.28,-1.95 -20.63,-5.58 -19.36,-9.04 -17.52,-12.24 -15.15,-15.07 -12.34,-17.45 -9.15,-19.31 -5.70,-20.59 -2.07,-21.27 1.62,-21.31 5.26,-20.71 8.74,-19.50 11.96,-17.71 14.83,-15.39 17.25,-12.61 19.16,-9.45 20.50,-6.02"/>
    <edge id="ring3" from="R3" to="R0" numLanes="2" speed="6.54" priority="3" width="3.46" spreadType="center" shape="20.50,-6.02 21.18,-2.85 21.36,0.39 21.06,3.61 20.27,6.76 19.02,9.74 17.32,12.51"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="176.78,102.79 17.32,12.51"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="17.32,12.51 176.78,102.79"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="13.93,240.00 -1.76,21.30"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="-1.76,21.30 13.93,240.00"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="1" speed="11.04" priority="1" width="3.46" spreadType="right" shape="-253.50,-2.01 -20.68,5.37"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="-20.68,5.37 -253.50,-2.01"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="2" speed="11.04" priority="1" width="3.46" spreadType="right" shape="199.15,5.11 20.50,-6.02"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="11.04" priority="1" width="3.46" spreadType="right" shape="20.50,-6.02 199.15,5.11"/>
    <roundabout nodes="R0 R1 R2 R3" edges="ring0 ring1 ring2 ring3"/>
</edges>
