<!-- netgen synth split_0_022: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-6.51" y="11.47" type="priority"/>
    <node id="Xpm" x="12.07" y="6.01" type="priority"/>
    <node id="Xmp" x="-12.07" y="-6.01" type="priority"/>
    <node id="Xmm" x="6.51" y="-11.47" type="priority"/>
    <node id="Ap0" x="256.26" y="-65.70" type="dead_end"/>
    <node id="Ap1" x="-250.71" y="83.17" type="dead_end"/>
    <node id="Am0" x="-182.75" y="44.11" type="dead_end"/>
    <node id="Am1" x="177.20" y="-61.59" type="dead_end"/>
    <node id="Bp0" x="57.04" y="211.55" type="dead_end"/>
    <node id="Bp1" x="-75.62" y="-206.09" type="dead_end"/>
    <node id="Bm0" x="-63.55" y="-232.04" type="dead_end"/>
    <node id="Bm1" x="82.13" y="226.59" type="dead_end"/>
</nodes>
