<connections>
    <connection from="ring0" to="A1_out" fromLane="0" toLane="0"/>
    <connection from="ring0" to="A1_out" fromLane="0" toLane="1"/>
    <connection from="ring0" to="A1_out" fromLane="1" toLane="1"/>
    <connection from="ring0" to="ring1" fromLane="0" toLane="0"/>
    <connection from="ring0" to="ring1" fromLane="1" toLane="1"/>
    <connection from="ring1" to="A2_out" fromLane="0" toLane="0"/>
    <connection from="ring1" to="A2_out" fromLane="0" toLane="1"/>
    <connection from="ring1" to="A2_out" fromLane="1" toLane="1"/>
    <connection from="ring1" to="ring2" fromLane="0" toLane="0"/>
    <connection from="ring1" to="ring2" fromLane="1" toLane="1"/>
    <connection from="ring2" to="A3_out" fromLane="0" toLane="0"/>
    <connection from="ring2" to="A3_out" fromLane="1" toLane="0"/>
    <connection from="ring2" to="ring3" fromLane="0" toLane="0"/>
    <connection from="ring2" to="ring3" fromLane="1" toLane="1"/>
    <connection from="ring3" to="A0_out" fromLane="0" toLane="0"/>
    <connection from="ring3" to="A0_out" fromLane="0" toLane="1"/>
    <connection from="ring3" to="A0_out" fromLane="1" toLane="1"/>
    <connection from="ring3" to="ring0" fromLane="0" toLane="0"/>
    <connection from="ring3" to="ring0" fromLane="1" toLane="1"/>
</connections>
