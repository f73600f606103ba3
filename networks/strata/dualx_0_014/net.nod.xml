<!-- netgen strata dualx_0_014: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="16.51" y="25.32" type="priority"/>
    <node id="Xpm" x="22.18" y="-6.61" type="priority"/>
    <node id="Xmp" x="-22.18" y="6.61" type="priority"/>
    <node id="Xmm" x="-16.51" y="-25.32" type="priority"/>
    <node id="Ap0" x="65.21" y="-248.94" type="dead_end"/>
    <node id="Ap1" x="-26.52" y="267.65" type="dead_end"/>
    <node id="Am0" x="-63.90" y="241.60" type="dead_end"/>
    <node id="Am1" x="25.22" y="-260.31" type="dead_end"/>
    <node id="Bp0" x="210.80" y="119.27" type="dead_end"/>
    <node id="Bp1" x="-216.47" y="-87.34" type="dead_end"/>
    <node id="Bm0" x="-214.09" y="-120.86" type="dead_end"/>
    <node id="Bm1" x="219.76" y="88.93" type="dead_end"/>
</nodes>
