<!-- netgen synth synth_0_047: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-224.36" y="-8.10" type="dead_end"/>
    <node id="A1" x="-112.21" y="-167.24" type="dead_end"/>
    <node id="A2i" x="154.53" y="-139.83" type="dead_end"/>
    <node id="A2o" x="153.50" y="-140.95" type="dead_end"/>
    <node id="A3" x="24.92" y="209.93" type="dead_end"/>
</nodes>
