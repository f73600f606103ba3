<!-- netgen strata dualx_0_005: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-5.08" y="40.64" type="priority"/>
    <node id="Xpm" x="32.56" y="2.49" type="priority"/>
    <node id="Xmp" x="-32.56" y="-2.49" type="priority"/>
    <node id="Xmm" x="5.08" y="-40.64" type="priority"/>
    <node id="Ap0" x="193.73" y="-160.83" type="dead_end"/>
    <node id="Ap1" x="-166.25" y="203.96" type="dead_end"/>
    <node id="Am0" x="-183.10" y="150.06" type="dead_end"/>
    <node id="Am1" x="155.62" y="-193.19" type="dead_end"/>
    <node id="Bp0" x="130.53" y="253.44" type="dead_end"/>
    <node id="Bp1" x="-168.17" y="-215.30" type="dead_end"/>
    <node id="Bm0" x="-123.24" y="-242.01" type="dead_end"/>
    <node id="Bm1" x="160.89" y="203.86" type="dead_end"/>
</nodes>
