<!-- netgen synth split_0_011: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="9.98" y="10.14" type="priority"/>
    <node id="Xpm" x="13.88" y="-16.51" type="priority"/>
    <node id="Xmp" x="-13.88" y="16.51" type="priority"/>
    <node id="Xmm" x="-9.98" y="-10.14" type="priority"/>
    <node id="Ap0" x="40.71" y="-199.88" type="dead_end"/>
    <node id="Ap1" x="-16.84" y="193.50" type="dead_end"/>
    <node id="Am0" x="-46.22" y="237.53" type="dead_end"/>
    <node id="Am1" x="22.35" y="-231.16" type="dead_end"/>
    <node id="Bp0" x="205.94" y="-42.18" type="dead_end"/>
    <node id="Bp1" x="-209.84" y="68.83" type="dead_end"/>
    <node id="Bm0" x="-253.17" y="54.79" type="dead_end"/>
    <node id="Bm1" x="257.06" y="-81.44" type="dead_end"/>
</nodes>
