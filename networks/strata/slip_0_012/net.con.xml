<!-- netgen strata slip_0_012: close_exits, nodes C,F -->
<connections>
    <connection from="A1_out" to="A1_out1" fromLane="0" toLane="0"/>
    <connection from="A1_out" to="A1_out2" fromLane="0" toLane="0"/>
</connections>
