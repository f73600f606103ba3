<!-- netgen synth split_0_022: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-3.04" y="10.98" type="allway_stop"/>
    <node id="Xpm" x="8.91" y="7.47" type="allway_stop"/>
    <node id="Xmp" x="-8.91" y="-7.47" type="allway_stop"/>
    <node id="Xmm" x="3.04" y="-10.98" type="allway_stop"/>
    <node id="Ap0" x="179.59" y="-42.65" type="dead_end"/>
    <node id="Ap1" x="-173.73" y="61.10" type="dead_end"/>
    <node id="Am0" x="-210.33" y="51.68" type="dead_end"/>
    <node id="Am1" x="204.47" y="-70.13" type="dead_end"/>
    <node id="Bp0" x="67.02" y="231.56" type="dead_end"/>
    <node id="Bp1" x="-78.97" y="-228.05" type="dead_end"/>
    <node id="Bm0" x="-68.98" y="-237.73" type="dead_end"/>
    <node id="Bm1" x="80.93" y="234.23" type="dead_end"/>
</nodes>
