<!-- netgen synth split_0_021: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="8.77" y="18.60" type="priority"/>
    <node id="Xpm" x="13.80" y="-2.80" type="priority"/>
    <node id="Xmp" x="-13.80" y="2.80" type="priority"/>
    <node id="Xmm" x="-8.77" y="-18.60" type="priority"/>
    <node id="Ap0" x="71.89" y="-250.19" type="dead_end"/>
    <node id="Ap1" x="-49.32" y="265.99" type="dead_end"/>
    <node id="Am0" x="-66.34" y="226.55" type="dead_end"/>
    <node id="Am1" x="43.76" y="-242.34" type="dead_end"/>
    <node id="Bp0" x="211.49" y="160.44" type="dead_end"/>
    <node id="Bp1" x="-216.52" y="-139.04" type="dead_end"/>
    <node id="Bm0" x="-219.33" y="-165.92" type="dead_end"/>
    <node id="Bm1" x="224.35" y="144.52" type="dead_end"/>
</nodes>
