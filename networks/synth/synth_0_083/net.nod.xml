<!-- netgen synth synth_0_083: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="38.83" y="282.75" type="dead_end"/>
    <node id="A1i" x="-264.69" y="51.28" type="dead_end"/>
    <node id="A1o" x="-263.89" y="55.21" type="dead_end"/>
    <node id="A2" x="-142.96" y="-213.72" type="dead_end"/>
    <node id="A3" x="259.51" y="-47.96" type="dead_end"/>
</nodes>
