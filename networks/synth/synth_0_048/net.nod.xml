<!-- netgen synth synth_0_048: layout irregular, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="-202.54" y="68.79" type="dead_end"/>
    <node id="A1i" x="-150.63" y="-159.11" type="dead_end"/>
    <node id="A1o" x="-152.83" y="-157.00" type="dead_end"/>
    <node id="A2i" x="102.72" y="-220.80" type="dead_end"/>
    <node id="A2o" x="100.88" y="-221.23" type="dead_end"/>
    <node id="A3i" x="122.89" y="240.91" type="dead_end"/>
    <node id="A3o" x="126.14" y="239.93" type="dead_end"/>
    <node id="A4" x="-98.37" y="174.37" type="dead_end"/>
</nodes>
