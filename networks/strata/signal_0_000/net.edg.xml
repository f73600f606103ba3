<!-- netgen strata signal_0_000: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="18.00" priority="2" width="3.60" spreadType="right" shape="-166.65,177.28 -25.02,26.62"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="18.00" priority="2" width="3.60" spreadType="right" shape="-25.02,26.62 -166.65,177.28"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="18.00" priority="2" width="3.60" spreadType="right" shape="-176.93,-237.79 -25.55,-34.34"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="18.00" priority="2" width="3.60" spreadType="right" shape="-25.55,-34.34 -176.93,-237.79"/>
    <edge id="A2_in" from="A2" to="C" numLanes="3" speed="18.00" priority="2" width="3.60" spreadType="right" shape="211.26,-156.57 29.86,-22.13"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="18.00" priority="2" width="3.60" spreadType="right" shape="29.86,-22.13 211.26,-156.57"/>
</edges>
