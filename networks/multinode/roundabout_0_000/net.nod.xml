<!-- netgen synth roundabout_0_000: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="-10.63" y="16.27" type="priority"/>
    <node id="R1" x="-17.24" y="-8.98" type="priority"/>
    <node id="R2" x="-0.67" y="-19.42" type="priority"/>
    <node id="A0" x="-117.61" y="250.18" type="dead_end"/>
    <node id="A1" x="-190.17" y="-73.61" type="dead_end"/>
    <node id="A2" x="-60.73" y="-255.81" type="dead_end"/>
</nodes>
