<!-- netgen synth synth_0_022: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="209.30" y="99.16" type="dead_end"/>
    <node id="A1" x="-249.93" y="101.89" type="dead_end"/>
    <node id="A2" x="-53.85" y="-270.49" type="dead_end"/>
</nodes>
