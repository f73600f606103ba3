<!-- netgen synth synth_0_088: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="278.36" y="-106.68" type="dead_end"/>
    <node id="A1" x="-281.62" y="85.97" type="dead_end"/>
    <node id="A2" x="-278.09" y="-96.62" type="dead_end"/>
</nodes>
