<!-- netgen synth split_0_000: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="3.29" y="12.56" type="priority"/>
    <node id="Xpm" x="7.86" y="-3.63" type="priority"/>
    <node id="Xmp" x="-7.86" y="3.63" type="priority"/>
    <node id="Xmm" x="-3.29" y="-12.56" type="priority"/>
    <node id="Ap0" x="72.03" y="-231.24" type="dead_end"/>
    <node id="Ap1" x="-60.88" y="240.17" type="dead_end"/>
    <node id="Am0" x="-75.99" y="245.29" type="dead_end"/>
    <node id="Am1" x="64.85" y="-254.22" type="dead_end"/>
    <node id="Bp0" x="178.40" y="152.81" type="dead_end"/>
    <node id="Bp1" x="-182.97" y="-136.62" type="dead_end"/>
    <node id="Bm0" x="-157.17" y="-135.80" type="dead_end"/>
    <node id="Bm1" x="161.73" y="119.61" type="dead_end"/>
</nodes>
