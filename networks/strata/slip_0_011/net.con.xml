<!-- netgen strata slip_0_011: close_exits, nodes C,D,M -->
<connections>
    <connection from="A2_in" to="A2_in2" fromLane="0" toLane="0"/>
    <connection from="A2_in" to="A2_in2" fromLane="1" toLane="1"/>
    <connection from="A2_in" to="slip" fromLane="0" toLane="0"/>
</connections>
