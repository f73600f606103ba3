<!-- netgen synth synth_0_073: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-185.76" y="-124.45" type="dead_end"/>
    <node id="A1" x="287.13" y="-38.30" type="dead_end"/>
    <node id="A2" x="45.77" y="194.38" type="dead_end"/>
    <node id="A3" x="-267.84" y="80.92" type="dead_end"/>
</nodes>
