<!-- netgen synth synth_0_076: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="234.24" y="152.12" type="dead_end"/>
    <node id="A1" x="-188.92" y="-173.10" type="dead_end"/>
    <node id="A2" x="-32.78" y="280.29" type="dead_end"/>
</nodes>
