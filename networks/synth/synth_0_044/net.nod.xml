<!-- netgen synth synth_0_044: layout irregular, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-99.49" y="-234.03" type="dead_end"/>
    <node id="A1i" x="109.15" y="-208.12" type="dead_end"/>
    <node id="A1o" x="105.91" y="-209.79" type="dead_end"/>
    <node id="A2" x="296.60" y="28.50" type="dead_end"/>
    <node id="A3" x="172.30" y="185.81" type="dead_end"/>
    <node id="A4" x="-2.42" y="231.49" type="dead_end"/>
    <node id="A5" x="-229.59" y="102.96" type="dead_end"/>
</nodes>
