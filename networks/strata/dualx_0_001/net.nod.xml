<!-- netgen strata dualx_0_001: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="32.57" y="1.38" type="priority"/>
    <node id="Xpm" x="2.71" y="-22.88" type="priority"/>
    <node id="Xmp" x="-2.71" y="22.88" type="priority"/>
    <node id="Xmm" x="-32.57" y="-1.38" type="priority"/>
    <node id="Ap0" x="-142.10" y="-140.53" type="dead_end"/>
    <node id="Ap1" x="177.38" y="119.03" type="dead_end"/>
    <node id="Am0" x="138.02" y="137.21" type="dead_end"/>
    <node id="Am1" x="-173.30" y="-115.71" type="dead_end"/>
    <node id="Bp0" x="212.25" y="-108.12" type="dead_end"/>
    <node id="Bp1" x="-182.39" y="132.38" type="dead_end"/>
    <node id="Bm0" x="-239.87" y="124.95" type="dead_end"/>
    <node id="Bm1" x="210.01" y="-149.21" type="dead_end"/>
</nodes>
