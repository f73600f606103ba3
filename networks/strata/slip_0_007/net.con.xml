<!-- netgen strata slip_0_007: close_exits, nodes C,F -->
<connections>
    <connection from="A0_out" to="A0_out1" fromLane="0" toLane="0"/>
    <connection from="A0_out" to="A0_out2" fromLane="0" toLane="0"/>
</connections>
