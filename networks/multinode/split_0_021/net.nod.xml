<!-- netgen synth split_0_021: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="4.37" y="18.67" type="priority"/>
    <node id="Xpm" x="10.66" y="-8.15" type="priority"/>
    <node id="Xmp" x="-10.66" y="8.15" type="priority"/>
    <node id="Xmm" x="-4.37" y="-18.67" type="priority"/>
    <node id="Ap0" x="58.30" y="-211.00" type="dead_end"/>
    <node id="Ap1" x="-43.27" y="221.52" type="dead_end"/>
    <node id="Am0" x="-68.76" y="255.54" type="dead_end"/>
    <node id="Am1" x="53.72" y="-266.06" type="dead_end"/>
    <node id="Bp0" x="192.68" y="150.43" type="dead_end"/>
    <node id="Bp1" x="-198.97" y="-123.61" type="dead_end"/>
    <node id="Bm0" x="-207.09" y="-160.51" type="dead_end"/>
    <node id="Bm1" x="213.38" y="133.69" type="dead_end"/>
</nodes>
