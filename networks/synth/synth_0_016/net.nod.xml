<!-- netgen synth synth_0_016: layout irregular, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-186.53" y="-90.45" type="dead_end"/>
    <node id="A1" x="47.51" y="-202.45" type="dead_end"/>
    <node id="A2" x="216.86" y="134.15" type="dead_end"/>
    <node id="A3" x="32.08" y="209.15" type="dead_end"/>
    <node id="A4" x="-141.78" y="250.80" type="dead_end"/>
</nodes>
