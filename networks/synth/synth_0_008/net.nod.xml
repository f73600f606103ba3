<!-- netgen synth synth_0_008: layout irregular, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="63.88" y="-184.93" type="dead_end"/>
    <node id="A0o" x="61.20" y="-186.11" type="dead_end"/>
    <node id="A1i" x="172.60" y="164.46" type="dead_end"/>
    <node id="A1o" x="175.31" y="161.57" type="dead_end"/>
    <node id="A2" x="-242.03" y="-76.40" type="dead_end"/>
</nodes>
