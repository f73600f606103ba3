<!-- netgen synth synth_0_053: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="117.90" y="163.58" type="dead_end"/>
    <node id="A1" x="-243.22" y="-160.90" type="dead_end"/>
    <node id="A2" x="63.35" y="-259.27" type="dead_end"/>
</nodes>
