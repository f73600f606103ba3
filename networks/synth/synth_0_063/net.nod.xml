<!-- netgen synth synth_0_063: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="178.60" y="-184.94" type="dead_end"/>
    <node id="A1" x="72.16" y="206.98" type="dead_end"/>
    <node id="A2" x="-289.17" y="74.84" type="dead_end"/>
    <node id="A3" x="-117.23" y="-232.18" type="dead_end"/>
</nodes>
