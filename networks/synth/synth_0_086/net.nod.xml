<!-- netgen synth synth_0_086: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-150.90" y="-254.61" type="dead_end"/>
    <node id="A1" x="206.24" y="87.93" type="dead_end"/>
    <node id="A2" x="-39.27" y="271.54" type="dead_end"/>
</nodes>
