<!-- netgen synth synth_0_005: layout y, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-280.59" y="-63.54" type="dead_end"/>
    <node id="A1i" x="182.68" y="-210.23" type="dead_end"/>
    <node id="A1o" x="180.03" y="-212.50" type="dead_end"/>
    <node id="A2" x="125.15" y="209.11" type="dead_end"/>
</nodes>
