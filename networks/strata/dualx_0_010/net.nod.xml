<!-- netgen strata dualx_0_010: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="31.39" y="13.12" type="priority"/>
    <node id="Xpm" x="27.64" y="-18.29" type="priority"/>
    <node id="Xmp" x="-27.64" y="18.29" type="priority"/>
    <node id="Xmm" x="-31.39" y="-13.12" type="priority"/>
    <node id="Ap0" x="4.98" y="-207.83" type="dead_end"/>
    <node id="Ap1" x="54.06" y="202.67" type="dead_end"/>
    <node id="Am0" x="-4.85" y="208.92" type="dead_end"/>
    <node id="Am1" x="-54.19" y="-203.76" type="dead_end"/>
    <node id="Bp0" x="272.49" y="-7.98" type="dead_end"/>
    <node id="Bp1" x="-268.73" y="39.38" type="dead_end"/>
    <node id="Bm0" x="-262.52" y="7.11" type="dead_end"/>
    <node id="Bm1" x="258.77" y="-38.51" type="dead_end"/>
</nodes>
