<!-- netgen synth synth_0_021: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="212.24" y="-163.15" type="dead_end"/>
    <node id="A0o" x="211.32" y="-164.34" type="dead_end"/>
    <node id="A1" x="-162.35" y="228.45" type="dead_end"/>
    <node id="A2" x="-141.61" y="-148.92" type="dead_end"/>
</nodes>
