<!-- netgen synth synth_0_024: layout y, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="191.39" y="225.67" type="dead_end"/>
    <node id="A1" x="-193.99" y="85.76" type="dead_end"/>
    <node id="A2" x="224.14" y="-49.45" type="dead_end"/>
</nodes>
