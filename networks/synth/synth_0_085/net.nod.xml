<!-- netgen synth synth_0_085: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="139.17" y="197.73" type="dead_end"/>
    <node id="A1" x="-222.90" y="150.59" type="dead_end"/>
    <node id="A2" x="-160.15" y="-142.24" type="dead_end"/>
    <node id="A3i" x="164.37" y="-186.96" type="dead_end"/>
    <node id="A3o" x="162.93" y="-188.55" type="dead_end"/>
</nodes>
