<!-- netgen synth synth_0_003: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="139.78" y="-168.07" type="dead_end"/>
    <node id="A1" x="221.44" y="68.36" type="dead_end"/>
    <node id="A2i" x="147.74" y="214.89" type="dead_end"/>
    <node id="A2o" x="151.85" y="211.34" type="dead_end"/>
    <node id="A3" x="-195.37" y="-11.44" type="dead_end"/>
    <node id="A4" x="5.54" y="-288.67" type="dead_end"/>
</nodes>
