<!-- netgen strata dualx_0_004: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-0.45" y="43.71" type="priority"/>
    <node id="Xpm" x="30.48" y="5.50" type="priority"/>
    <node id="Xmp" x="-30.48" y="-5.50" type="priority"/>
    <node id="Xmm" x="0.45" y="-43.71" type="priority"/>
    <node id="Ap0" x="155.84" y="-149.36" type="dead_end"/>
    <node id="Ap1" x="-125.81" y="198.57" type="dead_end"/>
    <node id="Am0" x="-174.78" y="172.76" type="dead_end"/>
    <node id="Am1" x="144.75" y="-221.97" type="dead_end"/>
    <node id="Bp0" x="119.48" y="240.27" type="dead_end"/>
    <node id="Bp1" x="-150.41" y="-202.07" type="dead_end"/>
    <node id="Bm0" x="-123.80" y="-247.34" type="dead_end"/>
    <node id="Bm1" x="154.73" y="209.14" type="dead_end"/>
</nodes>
