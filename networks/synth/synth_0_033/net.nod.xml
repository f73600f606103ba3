<!-- netgen synth synth_0_033: layout y, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-211.47" y="-110.93" type="dead_end"/>
    <node id="A1" x="146.66" y="-146.64" type="dead_end"/>
    <node id="A2i" x="-16.70" y="267.19" type="dead_end"/>
    <node id="A2o" x="-12.07" y="267.44" type="dead_end"/>
</nodes>
