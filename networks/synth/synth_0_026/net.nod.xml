<!-- netgen synth synth_0_026: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="122.19" y="-191.43" type="dead_end"/>
    <node id="A1" x="255.37" y="51.96" type="dead_end"/>
    <node id="A2" x="-221.21" y="33.74" type="dead_end"/>
</nodes>
