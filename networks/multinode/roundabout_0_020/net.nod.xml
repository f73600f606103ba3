<!-- netgen synth roundabout_0_020: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<nodes>
    <node id="R0" x="22.51" y="18.99" type="priority"/>
    <node id="R1" x="1.42" y="29.41" type="priority"/>
    <node id="R2" x="-18.24" y="23.12" type="priority"/>
    <node id="R3" x="-27.41" y="-10.76" type="priority"/>
    <node id="R4" x="-12.82" y="-26.51" type="priority"/>
    <node id="R5" x="25.27" y="-15.11" type="priority"/>
    <node id="A0" x="149.48" y="142.40" type="dead_end"/>
    <node id="A1" x="52.58" y="280.79" type="dead_end"/>
    <node id="A2" x="-89.37" y="258.68" type="dead_end"/>
    <node id="A3" x="-274.01" y="-22.47" type="dead_end"/>
    <node id="A4" x="-49.22" y="-214.73" type="dead_end"/>
    <node id="A5" x="211.75" y="-183.48" type="dead_end"/>
</nodes>
