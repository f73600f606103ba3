<!-- netgen synth synth_0_029: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-192.39" y="94.96" type="dead_end"/>
    <node id="A1" x="257.66" y="-15.31" type="dead_end"/>
    <node id="A2" x="216.67" y="56.44" type="dead_end"/>
</nodes>
