<!-- netgen synth synth_0_030: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="47.75" y="-256.39" type="dead_end"/>
    <node id="A1" x="-64.71" y="184.58" type="dead_end"/>
    <node id="A2" x="-249.34" y="49.46" type="dead_end"/>
</nodes>
