<!-- netgen synth synth_0_091: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="46.84" y="-279.00" type="dead_end"/>
    <node id="A1" x="217.27" y="-162.48" type="dead_end"/>
    <node id="A2i" x="167.32" y="230.11" type="dead_end"/>
    <node id="A2o" x="171.54" y="226.99" type="dead_end"/>
    <node id="A3" x="-92.23" y="210.81" type="dead_end"/>
    <node id="A4i" x="-275.81" y="-39.35" type="dead_end"/>
    <node id="A4o" x="-276.14" y="-36.94" type="dead_end"/>
</nodes>
