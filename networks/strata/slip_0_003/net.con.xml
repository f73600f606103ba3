<!-- netgen strata slip_0_003: close_exits, nodes C,D,M -->
<connections>
    <connection from="A0_in" to="A0_in2" fromLane="0" toLane="0"/>
    <connection from="A0_in" to="A0_in2" fromLane="1" toLane="1"/>
    <connection from="A0_in" to="slip" fromLane="0" toLane="0"/>
</connections>
