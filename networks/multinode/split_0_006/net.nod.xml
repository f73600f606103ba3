<!-- netgen synth split_0_006: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-8.37" y="7.14" type="priority"/>
    <node id="Xpm" x="10.37" y="4.93" type="priority"/>
    <node id="Xmp" x="-10.37" y="-4.93" type="priority"/>
    <node id="Xmm" x="8.37" y="-7.14" type="priority"/>
    <node id="Ap0" x="182.98" y="-15.42" type="dead_end"/>
    <node id="Ap1" x="-180.97" y="27.49" type="dead_end"/>
    <node id="Am0" x="-246.86" y="22.95" type="dead_end"/>
    <node id="Am1" x="244.85" y="-35.03" type="dead_end"/>
    <node id="Bp0" x="19.80" y="177.02" type="dead_end"/>
    <node id="Bp1" x="-38.54" y="-174.81" type="dead_end"/>
    <node id="Bm0" x="-20.76" y="-182.78" type="dead_end"/>
    <node id="Bm1" x="39.50" y="180.57" type="dead_end"/>
</nodes>
