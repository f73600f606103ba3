<!-- netgen strata dualx_0_003: long_dual_crossing, nodes Xm,Xp -->
<nodes>
    <node id="Xp" x="25.29" y="14.37" type="priority"/>
    <node id="Xm" x="-25.29" y="-14.37" type="priority"/>
    <node id="Ap0" x="176.53" y="-164.07" type="dead_end"/>
    <node id="Ap1" x="-125.95" y="192.81" type="dead_end"/>
    <node id="Am0" x="-151.34" y="134.35" type="dead_end"/>
    <node id="Am1" x="100.76" y="-163.08" type="dead_end"/>
    <node id="B0" x="236.99" y="134.64" type="dead_end"/>
    <node id="B1" x="-249.30" y="-141.63" type="dead_end"/>
</nodes>
