<!-- netgen synth synth_0_070: layout irregular, control traffic_light -->
<connections>
    <connection from="A1_in" to="A2_out" fromLane="0" toLane="0"/>
    <connection from="A1_in" to="A0_out" fromLane="0" toLane="0"/>
    <connection from="A2_in" to="A0_out" fromLane="0" toLane="0"/>
    <connection from="A2_in" to="A2_out" fromLane="0" toLane="0"/>
</connections>
