<!-- netgen synth synth_0_070: layout irregular, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="33.98" y="253.57" type="dead_end"/>
    <node id="A1" x="-196.25" y="90.72" type="dead_end"/>
    <node id="A2" x="46.29" y="-207.60" type="dead_end"/>
</nodes>
