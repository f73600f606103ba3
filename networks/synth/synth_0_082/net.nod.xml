<!-- netgen synth synth_0_082: layout t, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="208.26" y="128.47" type="dead_end"/>
    <node id="A1" x="-256.06" y="-33.21" type="dead_end"/>
    <node id="A2i" x="2.15" y="-285.42" type="dead_end"/>
    <node id="A2o" x="0.30" y="-285.65" type="dead_end"/>
</nodes>
