<!-- netgen synth split_0_004: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-13.88" y="14.87" type="priority"/>
    <node id="Xpm" x="8.67" y="9.76" type="priority"/>
    <node id="Xmp" x="-8.67" y="-9.76" type="priority"/>
    <node id="Xmm" x="13.88" y="-14.87" type="priority"/>
    <node id="Ap0" x="225.80" y="-39.41" type="dead_end"/>
    <node id="Ap1" x="-231.01" y="64.04" type="dead_end"/>
    <node id="Am0" x="-221.80" y="38.51" type="dead_end"/>
    <node id="Am1" x="227.01" y="-63.13" type="dead_end"/>
    <node id="Bp0" x="-52.51" y="197.51" type="dead_end"/>
    <node id="Bp1" x="29.97" y="-192.41" type="dead_end"/>
    <node id="Bm0" x="54.83" y="-208.45" type="dead_end"/>
    <node id="Bm1" x="-32.28" y="203.35" type="dead_end"/>
</nodes>
