<!-- netgen synth synth_0_002: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-165.80" y="116.61" type="dead_end"/>
    <node id="A1" x="59.93" y="-224.13" type="dead_end"/>
    <node id="A2" x="181.55" y="-127.07" type="dead_end"/>
</nodes>
