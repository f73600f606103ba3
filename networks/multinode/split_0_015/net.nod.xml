<!-- netgen synth split_0_015: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="9.55" y="10.26" type="priority"/>
    <node id="Xpm" x="8.15" y="-17.41" type="priority"/>
    <node id="Xmp" x="-8.15" y="17.41" type="priority"/>
    <node id="Xmm" x="-9.55" y="-10.26" type="priority"/>
    <node id="Ap0" x="-1.28" y="-204.92" type="dead_end"/>
    <node id="Ap1" x="18.98" y="197.78" type="dead_end"/>
    <node id="Am0" x="2.15" y="222.19" type="dead_end"/>
    <node id="Am1" x="-19.85" y="-215.04" type="dead_end"/>
    <node id="Bp0" x="237.46" y="-81.78" type="dead_end"/>
    <node id="Bp1" x="-236.07" y="109.46" type="dead_end"/>
    <node id="Bm0" x="-231.66" y="79.44" type="dead_end"/>
    <node id="Bm1" x="230.27" y="-107.12" type="dead_end"/>
</nodes>
