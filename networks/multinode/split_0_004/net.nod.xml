<!-- netgen synth split_0_004: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-14.09" y="11.33" type="priority"/>
    <node id="Xpm" x="10.47" y="5.77" type="priority"/>
    <node id="Xmp" x="-10.47" y="-5.77" type="priority"/>
    <node id="Xmm" x="14.09" y="-11.33" type="priority"/>
    <node id="Ap0" x="180.50" y="-32.73" type="dead_end"/>
    <node id="Ap1" x="-184.11" y="49.84" type="dead_end"/>
    <node id="Am0" x="-227.60" y="43.40" type="dead_end"/>
    <node id="Am1" x="231.21" y="-60.51" type="dead_end"/>
    <node id="Bp0" x="-59.31" y="225.14" type="dead_end"/>
    <node id="Bp1" x="34.76" y="-219.58" type="dead_end"/>
    <node id="Bm0" x="52.72" y="-193.98" type="dead_end"/>
    <node id="Bm1" x="-28.17" y="188.42" type="dead_end"/>
</nodes>
