<!-- netgen synth synth_0_029: layout fork, control priority -->
<connections>
    <connection from="A0_in" to="A1_out" fromLane="0" toLane="0"/>
    <connection from="A0_in" to="A2_out" fromLane="0" toLane="0"/>
    <connection from="A0_in" to="A2_out" fromLane="1" toLane="0"/>
    <connection from="A0_in" to="A2_out" fromLane="2" toLane="0"/>
</connections>
