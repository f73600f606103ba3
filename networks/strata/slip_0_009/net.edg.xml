<!-- netgen strata slip_0_009: close_exits, nodes C,D,M -->
<edges>
    <edge id="A0_in" from="A0i" to="C" numLanes="2" speed="12.89" priority="3" width="3.54" spreadType="right" shape="130.93,168.37 -1.18,0.93"/>
    <edge id="A0_out" from="C" to="A0o" numLanes="2" speed="12.89" priority="3" width="3.54" spreadType="right" shape="1.18,-0.93 133.28,166.51"/>
    <edge id="A1_in" from="A1" to="C" numLanes="1" speed="12.89" priority="2" width="3.54" spreadType="right" shape="-118.50,146.36 -0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="1" speed="12.89" priority="2" width="3.54" spreadType="right" shape="0.00,0.00 -118.50,146.36"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="12.89" priority="3" width="3.54" spreadType="right" shape="-138.50,-157.24 0.00,-0.00"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="12.89" priority="3" width="3.54" spreadType="right" shape="-0.00,0.00 -138.50,-157.24"/>
    <edge id="A3_in" from="A3i" to="D" numLanes="1" speed="12.89" priority="2" width="3.54" spreadType="right" shape="188.52,-139.14 42.17,-29.18"/>
    <edge id="A3_in2" from="D" to="C" numLanes="1" speed="12.89" priority="2" width="3.54" spreadType="right" shape="42.17,-29.18 1.20,1.60"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="1" speed="12.89" priority="2" width="3.54" spreadType="right" shape="-1.20,-1.60 186.11,-142.34"/>
    <edge id="slip" from="D" to="M" numLanes="1" speed="9.02" priority="1" width="3.54" spreadType="center" shape="42.17,-29.18 40.56,-21.33 36.61,-18.24 32.85,-15.08 29.35,-11.92 26.18,-8.84 23.39,-5.90 21.07,-3.19 19.28,-0.78 18.09,1.25 17.56,2.83 17.77,3.88"/>
    <edge id="slip_out" from="M" to="SL" numLanes="1" speed="9.02" priority="1" width="3.54" spreadType="center" shape="17.77,3.88 141.17,160.29"/>
</edges>
