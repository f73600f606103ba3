<!-- netgen synth synth_0_071: layout staggered, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="18.46" y="-269.79" type="dead_end"/>
    <node id="A1" x="185.06" y="-218.86" type="dead_end"/>
    <node id="A2" x="39.97" y="290.26" type="dead_end"/>
    <node id="A3" x="-190.36" y="62.69" type="dead_end"/>
</nodes>
