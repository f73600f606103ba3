<!-- netgen strata slip_0_013: close_exits, nodes C,F -->
<connections>
    <connection from="A3_out" to="A3_out1" fromLane="0" toLane="0"/>
    <connection from="A3_out" to="A3_out2" fromLane="0" toLane="0"/>
</connections>
