<!-- netgen strata signal_0_014: large_signalised, nodes C -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="2" speed="19.25" priority="2" width="3.22" spreadType="right" shape="248.79,-28.48 42.34,-4.85"/>
    <edge id="A0_out" from="C" to="A0" numLanes="3" speed="19.25" priority="2" width="3.22" spreadType="right" shape="42.34,-4.85 248.79,-28.48"/>
    <edge id="A1_in" from="A1" to="C" numLanes="2" speed="19.25" priority="2" width="3.22" spreadType="right" shape="9.08,218.58 1.53,36.83"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="19.25" priority="2" width="3.22" spreadType="right" shape="1.53,36.83 9.08,218.58"/>
    <edge id="A2_in" from="A2" to="C" numLanes="4" speed="19.25" priority="2" width="3.22" spreadType="right" shape="-297.49,-15.88 -43.44,-2.32"/>
    <edge id="A2_out" from="C" to="A2" numLanes="2" speed="19.25" priority="2" width="3.22" spreadType="right" shape="-43.44,-2.32 -297.49,-15.88"/>
    <edge id="A3_in" from="A3" to="C" numLanes="3" speed="19.25" priority="2" width="3.22" spreadType="right" shape="-26.97,-216.97 -4.84,-38.96"/>
    <edge id="A3_out" from="C" to="A3" numLanes="3" speed="19.25" priority="2" width="3.22" spreadType="right" shape="-4.84,-38.96 -26.97,-216.97"/>
</edges>
