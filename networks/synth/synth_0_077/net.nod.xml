<!-- netgen synth synth_0_077: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="263.41" y="20.52" type="dead_end"/>
    <node id="A0o" x="263.74" y="15.78" type="dead_end"/>
    <node id="A1i" x="-250.60" y="116.89" type="dead_end"/>
    <node id="A1o" x="-249.68" y="119.99" type="dead_end"/>
    <node id="A2" x="-11.41" y="-236.73" type="dead_end"/>
</nodes>
