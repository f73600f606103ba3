<!-- netgen synth synth_0_036: layout staggered, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-277.62" y="-57.95" type="dead_end"/>
    <node id="A1i" x="-23.07" y="-202.49" type="dead_end"/>
    <node id="A1o" x="-27.12" y="-202.16" type="dead_end"/>
    <node id="A2" x="282.51" y="90.32" type="dead_end"/>
    <node id="A3" x="57.46" y="230.39" type="dead_end"/>
</nodes>
