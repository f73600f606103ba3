<!-- netgen synth synth_0_014: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="89.47" y="269.75" type="dead_end"/>
    <node id="A1" x="-175.31" y="111.60" type="dead_end"/>
    <node id="A2" x="-86.34" y="-203.22" type="dead_end"/>
    <node id="A3" x="177.73" y="-100.55" type="dead_end"/>
</nodes>
