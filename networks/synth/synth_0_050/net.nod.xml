<!-- netgen synth synth_0_050: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="111.20" y="-171.62" type="dead_end"/>
    <node id="A1" x="288.06" y="27.79" type="dead_end"/>
    <node id="A2i" x="134.06" y="157.85" type="dead_end"/>
    <node id="A2o" x="135.43" y="156.68" type="dead_end"/>
    <node id="A3" x="14.88" y="265.28" type="dead_end"/>
    <node id="A4" x="-154.26" y="108.48" type="dead_end"/>
</nodes>
