<!-- netgen synth split_0_014: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="3.48" y="-10.89" type="priority"/>
    <node id="Xpm" x="-9.34" y="-11.64" type="priority"/>
    <node id="Xmp" x="9.34" y="11.64" type="priority"/>
    <node id="Xmm" x="-3.48" y="10.89" type="priority"/>
    <node id="Ap0" x="-237.79" y="-25.12" type="dead_end"/>
    <node id="Ap1" x="231.93" y="2.59" type="dead_end"/>
    <node id="Am0" x="191.01" y="22.36" type="dead_end"/>
    <node id="Am1" x="-185.14" y="0.17" type="dead_end"/>
    <node id="Bp0" x="-54.10" y="-232.02" type="dead_end"/>
    <node id="Bp1" x="66.91" y="232.78" type="dead_end"/>
    <node id="Bm0" x="51.18" y="220.83" type="dead_end"/>
    <node id="Bm1" x="-64.00" y="-221.59" type="dead_end"/>
</nodes>
