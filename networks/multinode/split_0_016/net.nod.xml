<!-- netgen synth split_0_016: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-4.43" y="11.12" type="priority"/>
    <node id="Xpm" x="14.24" y="8.67" type="priority"/>
    <node id="Xmp" x="-14.24" y="-8.67" type="priority"/>
    <node id="Xmm" x="4.43" y="-11.12" type="priority"/>
    <node id="Ap0" x="245.42" y="-21.68" type="dead_end"/>
    <node id="Ap1" x="-235.61" y="41.46" type="dead_end"/>
    <node id="Am0" x="-248.82" y="22.13" type="dead_end"/>
    <node id="Am1" x="239.01" y="-41.91" type="dead_end"/>
    <node id="Bp0" x="80.66" y="182.63" type="dead_end"/>
    <node id="Bp1" x="-99.33" y="-180.18" type="dead_end"/>
    <node id="Bm0" x="-99.11" y="-219.81" type="dead_end"/>
    <node id="Bm1" x="117.78" y="217.36" type="dead_end"/>
</nodes>
