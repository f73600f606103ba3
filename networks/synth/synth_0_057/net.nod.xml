<!-- netgen synth synth_0_057: layout cross, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="204.96" y="-195.72" type="dead_end"/>
    <node id="A1" x="165.66" y="240.58" type="dead_end"/>
    <node id="A2" x="-167.26" y="207.73" type="dead_end"/>
    <node id="A3" x="-71.22" y="-198.53" type="dead_end"/>
</nodes>
