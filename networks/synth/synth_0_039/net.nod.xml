<!-- netgen synth synth_0_039: layout staggered, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="-91.44" y="190.93" type="dead_end"/>
    <node id="A1" x="-217.37" y="-148.42" type="dead_end"/>
    <node id="A2" x="53.11" y="-230.96" type="dead_end"/>
    <node id="A3" x="191.93" y="180.26" type="dead_end"/>
</nodes>
