<!-- netgen synth synth_0_010: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="51.92" y="257.72" type="dead_end"/>
    <node id="A1" x="-237.53" y="29.55" type="dead_end"/>
    <node id="A2" x="-57.16" y="-279.72" type="dead_end"/>
    <node id="A3" x="151.96" y="-160.24" type="dead_end"/>
</nodes>
