<!-- netgen synth synth_0_042: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="262.95" y="123.01" type="dead_end"/>
    <node id="A1i" x="70.63" y="279.41" type="dead_end"/>
    <node id="A1o" x="73.68" y="278.63" type="dead_end"/>
    <node id="A2" x="-122.46" y="203.49" type="dead_end"/>
    <node id="A3" x="-191.24" y="-89.62" type="dead_end"/>
    <node id="A4" x="-122.19" y="-209.62" type="dead_end"/>
    <node id="A5" x="182.65" y="-178.37" type="dead_end"/>
</nodes>
