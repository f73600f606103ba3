<!-- netgen synth synth_0_069: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="85.92" y="-206.01" type="dead_end"/>
    <node id="A0o" x="82.31" y="-207.48" type="dead_end"/>
    <node id="A1" x="194.99" y="208.81" type="dead_end"/>
    <node id="A2" x="-189.26" y="142.04" type="dead_end"/>
    <node id="A3" x="-170.83" y="-103.06" type="dead_end"/>
</nodes>
