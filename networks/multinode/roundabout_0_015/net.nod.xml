<!-- netgen synth roundabout_0_015: roundabout, nodes R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="17.32" y="12.51" type="priority"/>
    <node id="R1" x="-1.76" y="21.30" type="priority"/>
    <node id="R2" x="-20.68" y="5.37" type="priority"/>
    <node id="R3" x="20.50" y="-6.02" type="priority"/>
    <node id="A0" x="176.78" y="102.79" type="dead_end"/>
    <node id="A1" x="13.93" y="240.00" type="dead_end"/>
    <node id="A2" x="-253.50" y="-2.01" type="dead_end"/>
    <node id="A3" x="199.15" y="5.11" type="dead_end"/>
</nodes>
