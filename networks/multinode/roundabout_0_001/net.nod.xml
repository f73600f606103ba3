<!-- netgen synth roundabout_0_001: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="-13.10" y="19.70" type="priority"/>
    <node id="R1" x="-23.62" y="-1.28" type="priority"/>
    <node id="R2" x="21.31" y="-10.27" type="priority"/>
    <node id="A0" x="-188.37" y="207.18" type="dead_end"/>
    <node id="A1" x="-202.02" y="42.60" type="dead_end"/>
    <node id="A2" x="217.96" y="-154.88" type="dead_end"/>
</nodes>
