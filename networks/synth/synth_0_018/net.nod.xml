<!-- netgen synth synth_0_018: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="115.84" y="222.04" type="dead_end"/>
    <node id="A0o" x="119.70" y="219.67" type="dead_end"/>
    <node id="A1" x="-106.17" y="-177.20" type="dead_end"/>
    <node id="A2i" x="120.71" y="-264.57" type="dead_end"/>
    <node id="A2o" x="118.81" y="-265.42" type="dead_end"/>
</nodes>
