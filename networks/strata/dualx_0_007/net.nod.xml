<!-- netgen strata dualx_0_007: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="4.74" y="-21.34" type="priority"/>
    <node id="Xm" x="-4.74" y="21.34" type="priority"/>
    <node id="Ap0" x="-216.31" y="-98.87" type="dead_end"/>
    <node id="Ap1" x="225.79" y="56.18" type="dead_end"/>
    <node id="Am0" x="158.27" y="78.52" type="dead_end"/>
    <node id="Am1" x="-167.76" y="-35.83" type="dead_end"/>
    <node id="B0" x="56.36" y="-253.67" type="dead_end"/>
    <node id="B1" x="-51.56" y="232.06" type="dead_end"/>
</nodes>
