<!-- netgen synth synth_0_074: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="238.20" y="-36.22" type="dead_end"/>
    <node id="A1" x="-180.71" y="-202.89" type="dead_end"/>
    <node id="A2i" x="141.11" y="-144.84" type="dead_end"/>
    <node id="A2o" x="137.78" y="-148.01" type="dead_end"/>
</nodes>
