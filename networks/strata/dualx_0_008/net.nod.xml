<!-- netgen strata dualx_0_008: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="35.44" y="-14.30" type="priority"/>
    <node id="Xpm" x="-10.39" y="-35.11" type="priority"/>
    <node id="Xmp" x="10.39" y="35.11" type="priority"/>
    <node id="Xmm" x="-35.44" y="14.30" type="priority"/>
    <node id="Ap0" x="-229.99" y="-134.80" type="dead_end"/>
    <node id="Ap1" x="255.04" y="85.39" type="dead_end"/>
    <node id="Am0" x="196.13" y="119.43" type="dead_end"/>
    <node id="Am1" x="-221.19" y="-70.02" type="dead_end"/>
    <node id="Bp0" x="113.84" y="-168.87" type="dead_end"/>
    <node id="Bp1" x="-68.01" y="189.67" type="dead_end"/>
    <node id="Bm0" x="-116.69" y="174.50" type="dead_end"/>
    <node id="Bm1" x="70.86" y="-195.30" type="dead_end"/>
</nodes>
