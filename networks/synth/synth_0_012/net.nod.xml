<!-- netgen synth synth_0_012: layout y, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-263.79" y="-81.92" type="dead_end"/>
    <node id="A1" x="183.41" y="-95.32" type="dead_end"/>
    <node id="A2" x="-70.48" y="291.09" type="dead_end"/>
</nodes>
