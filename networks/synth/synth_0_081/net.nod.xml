<!-- netgen synth synth_0_081: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-196.77" y="11.45" type="dead_end"/>
    <node id="A1" x="15.47" y="-234.10" type="dead_end"/>
    <node id="A2" x="192.63" y="54.54" type="dead_end"/>
    <node id="A3i" x="106.99" y="240.37" type="dead_end"/>
    <node id="A3o" x="110.64" y="238.71" type="dead_end"/>
</nodes>
