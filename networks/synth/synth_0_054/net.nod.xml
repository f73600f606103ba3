<!-- netgen synth synth_0_054: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="131.16" y="264.80" type="dead_end"/>
    <node id="A0o" x="133.37" y="263.69" type="dead_end"/>
    <node id="A1i" x="-240.78" y="109.50" type="dead_end"/>
    <node id="A1o" x="-239.63" y="111.98" type="dead_end"/>
    <node id="A2" x="-247.39" y="-125.94" type="dead_end"/>
    <node id="A3" x="5.22" y="-223.14" type="dead_end"/>
    <node id="A4" x="168.50" y="-118.33" type="dead_end"/>
    <node id="A5" x="248.41" y="82.93" type="dead_end"/>
</nodes>
