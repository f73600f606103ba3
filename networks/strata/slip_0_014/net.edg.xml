<!-- netgen strata slip_0_014: close_exits, nodes C,F -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="14.62" priority="3" width="3.07" spreadType="right" shape="134.71,199.83 -0.00,0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="14.62" priority="3" width="3.07" spreadType="right" shape="0.00,-0.00 134.71,199.83"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="14.62" priority="2" width="3.07" spreadType="right" shape="-165.85,103.53 -0.00,-0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="14.62" priority="2" width="3.07" spreadType="right" shape="0.00,0.00 -165.85,103.53"/>
    <edge id="A2_in" from="A2i" to="C" numLanes="2" speed="14.62" priority="3" width="3.07" spreadType="right" shape="-138.83,-135.09 1.04,-1.08"/>
    <edge id="A2_out" from="C" to="F" numLanes="1" speed="14.62" priority="3" width="3.07" spreadType="right" shape="-1.04,1.08 -15.63,-12.90"/>
    <edge id="A2_out1" from="F" to="A2o" numLanes="1" speed="14.62" priority="3" width="3.07" spreadType="right" shape="-15.63,-12.90 -140.91,-132.93"/>
    <edge id="A2_out2" from="F" to="A2f" numLanes="1" speed="14.62" priority="3" width="3.07" spreadType="right" shape="-15.63,-12.90 -176.40,-78.12"/>
    <edge id="A3_in" from="A3" to="C" numLanes="1" speed="14.62" priority="2" width="3.07" spreadType="right" shape="124.19,-156.72 0.00,0.00"/>
    <edge id="A3_out" from="C" to="A3" numLanes="1" speed="14.62" priority="2" width="3.07" spreadType="right" shape="-0.00,-0.00 124.19,-156.72"/>
</edges>
