<!-- netgen synth synth_0_041: layout t, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="124.35" y="-253.56" type="dead_end"/>
    <node id="A0o" x="119.69" y="-255.79" type="dead_end"/>
    <node id="A1" x="-91.07" y="176.83" type="dead_end"/>
    <node id="A2" x="236.27" y="-43.28" type="dead_end"/>
</nodes>
