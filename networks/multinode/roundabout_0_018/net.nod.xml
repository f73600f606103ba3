<!-- netgen synth roundabout_0_018: roundabout, nodes B3d,B3m,R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="9.39" y="10.52" type="priority"/>
    <node id="R1" x="-10.89" y="8.95" type="priority"/>
    <node id="R2" x="-10.48" y="-9.43" type="priority"/>
    <node id="R3" x="7.24" y="-12.10" type="priority"/>
    <node id="A0" x="181.00" y="188.05" type="dead_end"/>
    <node id="A1" x="-127.84" y="197.37" type="dead_end"/>
    <node id="A2" x="-205.59" y="-75.73" type="dead_end"/>
    <node id="A3" x="168.64" y="-159.63" type="dead_end"/>
    <node id="B3d" x="33.08" y="-35.71" type="priority"/>
    <node id="B3m" x="33.71" y="35.68" type="priority"/>
</nodes>
