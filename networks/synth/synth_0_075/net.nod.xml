<!-- netgen synth synth_0_075: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="162.29" y="-164.39" type="dead_end"/>
    <node id="A0o" x="160.72" y="-165.93" type="dead_end"/>
    <node id="A1i" x="-154.90" y="167.44" type="dead_end"/>
    <node id="A1o" x="-153.07" y="169.12" type="dead_end"/>
    <node id="A2" x="227.62" y="75.83" type="dead_end"/>
</nodes>
