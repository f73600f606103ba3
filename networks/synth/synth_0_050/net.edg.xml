<!-- netgen synth synth_0_050: layout irregular, control priority -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="3" speed="11.70" priority="1" width="3.32" spreadType="right" shape="111.20,-171.62 0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="4" speed="11.70" priority="1" width="3.32" spreadType="right" shape="0.00,0.00 111.20,-171.62"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="14.93" priority="3" width="3.12" spreadType="right" shape="288.06,27.79 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="14.93" priority="3" width="3.12" spreadType="right" shape="0.00,0.00 288.06,27.79"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="2" speed="12.19" priority="1" width="3.08" spreadType="right" shape="134.06,157.85 -0.68,0.59"/>
    <edge id="A2_out" from="C" to="A2o" numLanes="1" speed="12.19" priority="1" width="3.08" spreadType="right" shape="0.68,-0.59 135.43,156.68"/>
    <edge id="A3_in" from="A3" to="C" numLanes="3" speed="9.84" priority="1" width="3.53" spreadType="right" shape="14.88,265.28 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="2" speed="9.84" priority="1" width="3.53" spreadType="right" shape="0.00,0.00 14.88,265.28"/>
    <edge id="A4_out" from="C" to="A4" numLanes="1" speed="15.41" priority="3" width="3.12" spreadType="center" shape="0.00,0.00 -4.92,0.90 -9.84,1.81 -14.75,2.71 -19.67,3.61 -24.59,4.52 -29.51,5.42 -34.42,6.32 -39.34,7.23 -44.26,8.13 -49.18,9.03 -51.73,9.50 -54.09,9.98 -58.92,11.24 -63.65,12.86 -68.25,14.83 -72.68,17.14 -76.93,19.78 -80.97,22.72 -84.77,25.97 -88.32,29.48 -90.91,32.40 -91.61,33.25 -94.81,37.09 -98.01,40.93 -101.21,44.78 -104.41,48.62 -107.61,52.46 -110.81,56.30 -114.01,60.14 -117.21,63.99 -120.41,67.83 -123.61,71.67 -126.81,75.51 -130.01,79.35 -133.21,83.19 -136.41,87.04 -139.61,90.88 -142.81,94.72 -146.01,98.56 -149.21,102.40 -152.41,106.25 -154.26,108.48"/>
</edges>
