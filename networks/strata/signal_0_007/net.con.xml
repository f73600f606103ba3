<!-- netgen strata signal_0_007: large_signalised, nodes C -->
<connections>
    <connection from="A0_in" to="A1_out" fromLane="0" toLane="0"/>
    <connection from="A0_in" to="A1_out" fromLane="1" toLane="1"/>
    <connection from="A0_in" to="A2_out" fromLane="2" toLane="1"/>
    <connection from="A0_in" to="A3_out" fromLane="3" toLane="2"/>
    <connection from="A1_in" to="A2_out" fromLane="0" toLane="0"/>
    <connection from="A1_in" to="A3_out" fromLane="0" toLane="1"/>
    <connection from="A1_in" to="A0_out" fromLane="1" toLane="2"/>
    <connection from="A2_in" to="A3_out" fromLane="0" toLane="0"/>
    <connection from="A2_in" to="A3_out" fromLane="1" toLane="1"/>
    <connection from="A2_in" to="A3_out" fromLane="2" toLane="2"/>
    <connection from="A2_in" to="A0_out" fromLane="2" toLane="0"/>
    <connection from="A2_in" to="A0_out" fromLane="3" toLane="1"/>
    <connection from="A2_in" to="A1_out" fromLane="3" toLane="2"/>
    <connection from="A3_in" to="A0_out" fromLane="0" toLane="0"/>
    <connection from="A3_in" to="A1_out" fromLane="1" toLane="1"/>
    <connection from="A3_in" to="A2_out" fromLane="2" toLane="2"/>
</connections>
