<!-- netgen synth roundabout_0_016: roundabout, nodes B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="14.73" y="13.08" type="priority"/>
    <node id="R1" x="-19.69" y="-0.15" type="priority"/>
    <node id="R2" x="-7.51" y="-18.21" type="priority"/>
    <node id="R3" x="18.43" y="-6.96" type="priority"/>
    <node id="A0" x="135.91" y="206.96" type="dead_end"/>
    <node id="A1" x="-207.97" y="48.85" type="dead_end"/>
    <node id="A2" x="-142.37" y="-174.69" type="dead_end"/>
    <node id="A3" x="199.62" y="-183.82" type="dead_end"/>
    <node id="B1d" x="-53.57" y="8.67" type="priority"/>
    <node id="B1m" x="-30.36" y="-44.72" type="priority"/>
    <node id="B3d" x="43.47" y="-31.40" type="priority"/>
    <node id="B3m" x="33.28" y="42.76" type="priority"/>
</nodes>
