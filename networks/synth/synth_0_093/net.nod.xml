<!-- netgen synth synth_0_093: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-87.77" y="-217.46" type="dead_end"/>
    <node id="A1" x="268.18" y="-75.89" type="dead_end"/>
    <node id="A2" x="194.59" y="107.73" type="dead_end"/>
    <node id="A3" x="51.57" y="267.60" type="dead_end"/>
    <node id="A4i" x="-155.56" y="222.35" type="dead_end"/>
    <node id="A4o" x="-153.36" y="223.35" type="dead_end"/>
</nodes>
