<!-- netgen strata dualx_0_006: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="12.26" y="33.29" type="priority"/>
    <node id="Xpm" x="31.85" y="-16.11" type="priority"/>
    <node id="Xmp" x="-31.85" y="16.11" type="priority"/>
    <node id="Xmm" x="-12.26" y="-33.29" type="priority"/>
    <node id="Ap0" x="105.88" y="-202.78" type="dead_end"/>
    <node id="Ap1" x="-61.77" y="219.96" type="dead_end"/>
    <node id="Am0" x="-121.13" y="241.25" type="dead_end"/>
    <node id="Am1" x="77.03" y="-258.43" type="dead_end"/>
    <node id="Bp0" x="248.18" y="125.19" type="dead_end"/>
    <node id="Bp1" x="-267.77" y="-75.80" type="dead_end"/>
    <node id="Bm0" x="-246.18" y="-124.41" type="dead_end"/>
    <node id="Bm1" x="265.77" y="75.02" type="dead_end"/>
</nodes>
