<!-- netgen synth split_0_005: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="8.40" y="3.20" type="priority"/>
    <node id="Xpm" x="1.93" y="-12.23" type="priority"/>
    <node id="Xmp" x="-1.93" y="12.23" type="priority"/>
    <node id="Xmm" x="-8.40" y="-3.20" type="priority"/>
    <node id="Ap0" x="-64.24" y="-169.94" type="dead_end"/>
    <node id="Ap1" x="74.56" y="160.92" type="dead_end"/>
    <node id="Am0" x="79.23" y="205.68" type="dead_end"/>
    <node id="Am1" x="-89.56" y="-196.66" type="dead_end"/>
    <node id="Bp0" x="150.88" y="-121.38" type="dead_end"/>
    <node id="Bp1" x="-144.41" y="136.80" type="dead_end"/>
    <node id="Bm0" x="-157.57" y="127.23" type="dead_end"/>
    <node id="Bm1" x="151.10" y="-142.65" type="dead_end"/>
</nodes>
