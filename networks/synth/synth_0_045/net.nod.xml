<!-- netgen synth synth_0_045: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="254.03" y="61.60" type="dead_end"/>
    <node id="A1" x="-254.91" y="-67.28" type="dead_end"/>
    <node id="A2" x="197.16" y="-205.66" type="dead_end"/>
</nodes>
