<!-- netgen strata dualx_0_009: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="19.68" y="-13.37" type="priority"/>
    <node id="Xm" x="-19.68" y="13.37" type="priority"/>
    <node id="Ap0" x="-110.94" y="-179.67" type="dead_end"/>
    <node id="Ap1" x="150.31" y="152.92" type="dead_end"/>
    <node id="Am0" x="140.78" y="217.66" type="dead_end"/>
    <node id="Am1" x="-180.15" y="-190.91" type="dead_end"/>
    <node id="B0" x="207.51" y="-140.98" type="dead_end"/>
    <node id="B1" x="-168.83" y="114.70" type="dead_end"/>
</nodes>
