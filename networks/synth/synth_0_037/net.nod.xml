<!-- netgen synth synth_0_037: layout y, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="87.74" y="268.44" type="dead_end"/>
    <node id="A0o" x="92.09" y="267.24" type="dead_end"/>
    <node id="A1i" x="-279.98" y="36.11" type="dead_end"/>
    <node id="A1o" x="-279.62" y="38.85" type="dead_end"/>
    <node id="A2" x="114.74" y="-210.80" type="dead_end"/>
</nodes>
