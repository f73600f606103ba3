<!-- netgen synth synth_0_067: layout y, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="139.73" y="-206.46" type="dead_end"/>
    <node id="A1" x="34.36" y="293.80" type="dead_end"/>
    <node id="A2" x="-170.72" y="-114.62" type="dead_end"/>
</nodes>
