<!-- netgen synth synth_0_015: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-160.93" y="219.81" type="dead_end"/>
    <node id="A1" x="-254.68" y="78.91" type="dead_end"/>
    <node id="A2" x="177.90" y="-166.45" type="dead_end"/>
    <node id="A3i" x="201.55" y="139.67" type="dead_end"/>
    <node id="A3o" x="204.62" y="135.13" type="dead_end"/>
</nodes>
