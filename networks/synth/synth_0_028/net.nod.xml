<!-- netgen synth synth_0_028: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="286.70" y="-23.92" type="dead_end"/>
    <node id="A1i" x="81.50" y="283.10" type="dead_end"/>
    <node id="A1o" x="84.16" y="282.33" type="dead_end"/>
    <node id="A2" x="-226.25" y="143.09" type="dead_end"/>
    <node id="A3i" x="-256.22" y="-68.82" type="dead_end"/>
    <node id="A3o" x="-257.13" y="-65.37" type="dead_end"/>
    <node id="A4" x="48.93" y="-285.66" type="dead_end"/>
    <node id="A5" x="213.38" y="-199.98" type="dead_end"/>
</nodes>
