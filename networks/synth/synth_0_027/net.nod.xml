<!-- netgen synth synth_0_027: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-261.30" y="-55.35" type="dead_end"/>
    <node id="A1" x="19.86" y="-244.95" type="dead_end"/>
    <node id="A2" x="192.98" y="77.34" type="dead_end"/>
    <node id="A3" x="58.44" y="228.44" type="dead_end"/>
    <node id="A4" x="-218.74" y="148.21" type="dead_end"/>
</nodes>
