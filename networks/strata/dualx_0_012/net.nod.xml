<!-- netgen strata dualx_0_012: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="19.80" y="-21.42" type="priority"/>
    <node id="Xm" x="-19.80" y="21.42" type="priority"/>
    <node id="Ap0" x="-104.86" y="-187.24" type="dead_end"/>
    <node id="Ap1" x="144.46" y="144.40" type="dead_end"/>
    <node id="Am0" x="134.48" y="226.65" type="dead_end"/>
    <node id="Am1" x="-174.09" y="-183.80" type="dead_end"/>
    <node id="B0" x="195.42" y="-211.42" type="dead_end"/>
    <node id="B1" x="-163.65" y="177.05" type="dead_end"/>
</nodes>
