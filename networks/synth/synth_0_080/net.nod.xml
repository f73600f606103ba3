<!-- netgen synth synth_0_080: layout staggered, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="251.65" y="149.81" type="dead_end"/>
    <node id="A1" x="-173.28" y="178.82" type="dead_end"/>
    <node id="A2" x="-226.97" y="-156.69" type="dead_end"/>
    <node id="A3" x="203.96" y="-147.53" type="dead_end"/>
</nodes>
