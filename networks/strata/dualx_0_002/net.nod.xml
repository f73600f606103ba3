<!-- netgen strata dualx_0_002: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-26.17" y="34.88" type="priority"/>
    <node id="Xpm" x="25.28" y="17.95" type="priority"/>
    <node id="Xmp" x="-25.28" y="-17.95" type="priority"/>
    <node id="Xmm" x="26.17" y="-34.88" type="priority"/>
    <node id="Ap0" x="230.44" y="-49.56" type="dead_end"/>
    <node id="Ap1" x="-231.34" y="102.38" type="dead_end"/>
    <node id="Am0" x="-203.05" y="40.55" type="dead_end"/>
    <node id="Am1" x="203.95" y="-93.37" type="dead_end"/>
    <node id="Bp0" x="-29.86" y="251.75" type="dead_end"/>
    <node id="Bp1" x="-21.59" y="-234.83" type="dead_end"/>
    <node id="Bm0" x="29.11" y="-207.96" type="dead_end"/>
    <node id="Bm1" x="22.34" y="191.03" type="dead_end"/>
</nodes>
