<!-- netgen synth synth_0_035: layout t, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-294.24" y="-38.75" type="dead_end"/>
    <node id="A1" x="247.27" y="31.79" type="dead_end"/>
    <node id="A2i" x="-13.03" y="-218.72" type="dead_end"/>
    <node id="A2o" x="-15.86" y="-218.53" type="dead_end"/>
</nodes>
