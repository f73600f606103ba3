<!-- netgen synth synth_0_025: layout y, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-131.40" y="154.89" type="dead_end"/>
    <node id="A1i" x="-235.87" y="-54.05" type="dead_end"/>
    <node id="A1o" x="-236.00" y="-50.00" type="dead_end"/>
    <node id="A2" x="201.31" y="25.58" type="dead_end"/>
</nodes>
