<!-- netgen synth synth_0_094: layout staggered, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="96.99" y="-177.08" type="dead_end"/>
    <node id="A1i" x="211.03" y="38.70" type="dead_end"/>
    <node id="A1o" x="212.11" y="33.49" type="dead_end"/>
    <node id="A2" x="-151.57" y="256.81" type="dead_end"/>
    <node id="A3" x="-261.18" y="-94.35" type="dead_end"/>
</nodes>
