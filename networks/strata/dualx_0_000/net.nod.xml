<!-- netgen strata dualx_0_000: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="30.01" y="-0.80" type="priority"/>
    <node id="Xpm" x="10.96" y="-29.62" type="priority"/>
    <node id="Xmp" x="-10.96" y="29.62" type="priority"/>
    <node id="Xmm" x="-30.01" y="0.80" type="priority"/>
    <node id="Ap0" x="-91.43" y="-184.52" type="dead_end"/>
    <node id="Ap1" x="132.41" y="154.10" type="dead_end"/>
    <node id="Am0" x="91.62" y="184.79" type="dead_end"/>
    <node id="Am1" x="-132.59" y="-154.38" type="dead_end"/>
    <node id="Bp0" x="216.67" y="-139.35" type="dead_end"/>
    <node id="Bp1" x="-197.62" y="168.17" type="dead_end"/>
    <node id="Bm0" x="-207.91" y="132.85" type="dead_end"/>
    <node id="Bm1" x="188.86" y="-161.67" type="dead_end"/>
</nodes>
