<!-- netgen synth synth_0_006: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="-62.12" y="212.44" type="dead_end"/>
    <node id="A0o" x="-57.46" y="214.44" type="dead_end"/>
    <node id="A1" x="-243.07" y="-84.08" type="dead_end"/>
    <node id="A2" x="221.41" y="-196.30" type="dead_end"/>
</nodes>
