<!-- netgen synth split_0_011: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="11.01" y="10.20" type="priority"/>
    <node id="Xpm" x="15.01" y="-17.15" type="priority"/>
    <node id="Xmp" x="-15.01" y="17.15" type="priority"/>
    <node id="Xmm" x="-11.01" y="-10.20" type="priority"/>
    <node id="Ap0" x="47.35" y="-238.17" type="dead_end"/>
    <node id="Ap1" x="-21.32" y="231.22" type="dead_end"/>
    <node id="Am0" x="-44.37" y="217.83" type="dead_end"/>
    <node id="Am1" x="18.35" y="-210.88" type="dead_end"/>
    <node id="Bp0" x="254.19" y="-54.73" type="dead_end"/>
    <node id="Bp1" x="-258.19" y="82.08" type="dead_end"/>
    <node id="Bm0" x="-206.66" y="42.04" type="dead_end"/>
    <node id="Bm1" x="210.66" y="-69.39" type="dead_end"/>
</nodes>
