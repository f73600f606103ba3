<!-- netgen strata dualx_0_011: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="9.69" y="22.14" type="priority"/>
    <node id="Xm" x="-9.69" y="-22.14" type="priority"/>
    <node id="Ap0" x="251.43" y="-24.96" type="dead_end"/>
    <node id="Ap1" x="-232.05" y="69.25" type="dead_end"/>
    <node id="Am0" x="-245.82" y="23.87" type="dead_end"/>
    <node id="Am1" x="226.44" y="-68.16" type="dead_end"/>
    <node id="B0" x="78.32" y="178.94" type="dead_end"/>
    <node id="B1" x="-86.59" y="-197.86" type="dead_end"/>
</nodes>
