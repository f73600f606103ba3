<!-- netgen synth split_0_008: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="10.98" y="7.30" type="allway_stop"/>
    <node id="Xpm" x="2.98" y="-13.45" type="allway_stop"/>
    <node id="Xmp" x="-2.98" y="13.45" type="allway_stop"/>
    <node id="Xmm" x="-10.98" y="-7.30" type="allway_stop"/>
    <node id="Ap0" x="-76.63" y="-219.83" type="dead_end"/>
    <node id="Ap1" x="90.59" y="213.67" type="dead_end"/>
    <node id="Am0" x="62.11" y="182.20" type="dead_end"/>
    <node id="Am1" x="-76.07" y="-176.04" type="dead_end"/>
    <node id="Bp0" x="177.60" y="-66.13" type="dead_end"/>
    <node id="Bp1" x="-169.59" y="86.88" type="dead_end"/>
    <node id="Bm0" x="-189.99" y="71.59" type="dead_end"/>
    <node id="Bm1" x="181.99" y="-92.34" type="dead_end"/>
</nodes>
