<!-- netgen synth split_0_005: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="10.69" y="4.96" type="priority"/>
    <node id="Xpm" x="1.91" y="-15.97" type="priority"/>
    <node id="Xmp" x="-1.91" y="15.97" type="priority"/>
    <node id="Xmm" x="-10.69" y="-4.96" type="priority"/>
    <node id="Ap0" x="-79.25" y="-209.42" type="dead_end"/>
    <node id="Ap1" x="91.85" y="198.41" type="dead_end"/>
    <node id="Am0" x="71.31" y="190.50" type="dead_end"/>
    <node id="Am1" x="-83.91" y="-179.48" type="dead_end"/>
    <node id="Bp0" x="159.86" y="-125.47" type="dead_end"/>
    <node id="Bp1" x="-151.08" y="146.39" type="dead_end"/>
    <node id="Bm0" x="-183.40" y="146.05" type="dead_end"/>
    <node id="Bm1" x="174.62" y="-166.97" type="dead_end"/>
</nodes>
