<!-- netgen synth synth_0_049: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-104.15" y="-172.03" type="dead_end"/>
    <node id="A1" x="93.64" y="-202.02" type="dead_end"/>
    <node id="A2i" x="151.77" y="240.41" type="dead_end"/>
    <node id="A2o" x="154.66" y="238.56" type="dead_end"/>
    <node id="A3" x="-63.17" y="184.11" type="dead_end"/>
</nodes>
