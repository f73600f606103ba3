<!-- netgen synth synth_0_078: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="200.93" y="-119.92" type="dead_end"/>
    <node id="A1" x="-188.92" y="78.15" type="dead_end"/>
    <node id="A2i" x="175.65" y="95.87" type="dead_end"/>
    <node id="A2o" x="177.67" y="92.07" type="dead_end"/>
</nodes>
