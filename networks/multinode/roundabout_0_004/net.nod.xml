<!-- netgen synth roundabout_0_004: roundabout, nodes B0d,B0m,B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="-1.47" y="23.17" type="priority"/>
    <node id="R1" x="-16.69" y="-16.15" type="priority"/>
    <node id="R2" x="-0.72" y="-23.21" type="priority"/>
    <node id="R3" x="20.99" y="-9.93" type="priority"/>
    <node id="A0" x="64.94" y="236.16" type="dead_end"/>
    <node id="A1" x="-226.58" y="-91.32" type="dead_end"/>
    <node id="A2" x="-4.93" y="-235.55" type="dead_end"/>
    <node id="A3" x="276.58" y="-35.77" type="dead_end"/>
    <node id="B0d" x="8.95" y="56.59" type="priority"/>
    <node id="B0m" x="-49.64" y="-27.95" type="priority"/>
    <node id="B1d" x="-49.64" y="-27.95" type="priority"/>
    <node id="B1m" x="-1.41" y="-58.20" type="priority"/>
    <node id="B3d" x="55.81" y="-13.45" type="priority"/>
    <node id="B3m" x="8.95" y="56.59" type="priority"/>
</nodes>
