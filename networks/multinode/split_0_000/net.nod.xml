<!-- netgen synth split_0_000: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="3.69" y="15.46" type="priority"/>
    <node id="Xpm" x="9.44" y="-4.94" type="priority"/>
    <node id="Xmp" x="-9.44" y="4.94" type="priority"/>
    <node id="Xmm" x="-3.69" y="-15.46" type="priority"/>
    <node id="Ap0" x="77.58" y="-246.60" type="dead_end"/>
    <node id="Ap1" x="-64.45" y="257.12" type="dead_end"/>
    <node id="Am0" x="-70.32" y="220.88" type="dead_end"/>
    <node id="Am1" x="57.19" y="-231.39" type="dead_end"/>
    <node id="Bp0" x="157.57" y="138.70" type="dead_end"/>
    <node id="Bp1" x="-163.32" y="-118.30" type="dead_end"/>
    <node id="Bm0" x="-151.06" y="-133.48" type="dead_end"/>
    <node id="Bm1" x="156.81" y="113.09" type="dead_end"/>
</nodes>
