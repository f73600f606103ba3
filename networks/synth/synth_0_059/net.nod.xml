<!-- netgen synth synth_0_059: layout irregular, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="233.01" y="-109.91" type="dead_end"/>
    <node id="A1" x="46.07" y="241.44" type="dead_end"/>
    <node id="A2i" x="-160.69" y="235.33" type="dead_end"/>
    <node id="A2o" x="-156.57" y="237.67" type="dead_end"/>
    <node id="A3" x="-112.15" y="-180.38" type="dead_end"/>
    <node id="A4" x="113.32" y="-166.65" type="dead_end"/>
</nodes>
