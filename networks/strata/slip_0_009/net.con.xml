<!-- netgen strata slip_0_009: close_exits, nodes C,D,M -->
<connections>
    <connection from="A3_in" to="A3_in2" fromLane="0" toLane="0"/>
    <connection from="A3_in" to="slip" fromLane="0" toLane="0"/>
</connections>
