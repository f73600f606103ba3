<!-- netgen synth synth_0_032: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="276.28" y="-87.16" type="dead_end"/>
    <node id="A1i" x="-217.09" y="21.16" type="dead_end"/>
    <node id="A1o" x="-216.47" y="26.78" type="dead_end"/>
    <node id="A2" x="-95.93" y="178.90" type="dead_end"/>
</nodes>
