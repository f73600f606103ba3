<!-- netgen strata dualx_0_015: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="-6.27" y="-30.31" type="priority"/>
    <node id="Xm" x="6.27" y="30.31" type="priority"/>
    <node id="Ap0" x="-224.32" y="-54.62" type="dead_end"/>
    <node id="Ap1" x="211.78" y="-6.01" type="dead_end"/>
    <node id="Am0" x="217.57" y="53.87" type="dead_end"/>
    <node id="Am1" x="-205.03" y="6.76" type="dead_end"/>
    <node id="B0" x="-43.73" y="-211.41" type="dead_end"/>
    <node id="B1" x="42.51" y="205.54" type="dead_end"/>
</nodes>
