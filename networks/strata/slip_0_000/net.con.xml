<!-- netgen strata slip_0_000: close_exits, nodes C,D,M -->
<connections>
    <connection from="A2_in" to="A2_in2" fromLane="0" toLane="0"/>
    <connection from="A2_in" to="slip" fromLane="0" toLane="0"/>
</connections>
