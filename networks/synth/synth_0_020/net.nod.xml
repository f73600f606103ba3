<!-- netgen synth synth_0_020: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="61.60" y="234.17" type="dead_end"/>
    <node id="A0o" x="66.07" y="233.39" type="dead_end"/>
    <node id="A1" x="-231.07" y="138.51" type="dead_end"/>
    <node id="A2" x="-235.77" y="-129.72" type="dead_end"/>
</nodes>
