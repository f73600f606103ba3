<!-- netgen synth synth_0_066: layout fork, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-245.31" y="-170.24" type="dead_end"/>
    <node id="A1" x="216.23" y="100.87" type="dead_end"/>
    <node id="A2" x="129.89" y="229.95" type="dead_end"/>
</nodes>
