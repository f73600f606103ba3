<!-- netgen synth synth_0_062: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="210.77" y="142.28" type="dead_end"/>
    <node id="A1" x="-75.96" y="207.64" type="dead_end"/>
    <node id="A2" x="-187.51" y="-218.46" type="dead_end"/>
    <node id="A3" x="247.07" y="-16.19" type="dead_end"/>
</nodes>
