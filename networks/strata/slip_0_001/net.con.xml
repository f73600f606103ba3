<!-- netgen strata slip_0_001: close_exits, nodes C,F -->
<connections>
    <connection from="A2_out" to="A2_out1" fromLane="0" toLane="0"/>
    <connection from="A2_out" to="A2_out2" fromLane="0" toLane="0"/>
</connections>
