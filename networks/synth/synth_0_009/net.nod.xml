<!-- netgen synth synth_0_009: layout cross, control traffic_light -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="282.94" y="-80.97" type="dead_end"/>
    <node id="A1" x="-6.37" y="260.72" type="dead_end"/>
    <node id="A2" x="-239.05" y="-48.90" type="dead_end"/>
    <node id="A3i" x="-70.97" y="-213.00" type="dead_end"/>
    <node id="A3o" x="-75.44" y="-211.46" type="dead_end"/>
</nodes>
