<!-- netgen strata slip_0_005: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="13.91" priority="3" width="3.40" spreadType="right" shape="164.84,104.85 -0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="13.91" priority="3" width="3.40" spreadType="right" shape="0.00,-0.00 164.84,104.85"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="13.91" priority="2" width="3.40" spreadType="right" shape="-159.35,202.59 -0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="13.91" priority="2" width="3.40" spreadType="right" shape="0.00,0.00 -159.35,202.59"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="1" speed="13.91" priority="3" width="3.40" spreadType="right" shape="-163.37,-159.44 1.04,-1.08"/>
    <edge id="A2_out" from="C" to="F" numLanes="1" speed="13.91" priority="3" width="3.40" spreadType="right" shape="-1.04,1.08 -17.94,-15.20"/>
    <edge id="A2_out1" from="F" to="A2o" numLanes="1" speed="13.91" priority="3" width="3.40" spreadType="right" shape="-17.94,-15.20 -165.45,-157.28"/>
    <edge id="A2_out2" from="F" to="A2f" numLanes="1" speed="13.91" priority="3" width="3.40" spreadType="right" shape="-17.94,-15.20 -208.88,-89.29"/>
</edges>
