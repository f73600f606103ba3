<!-- netgen synth split_0_014: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="8.06" y="-5.64" type="priority"/>
    <node id="Xpm" x="-11.30" y="-6.78" type="priority"/>
    <node id="Xmp" x="11.30" y="6.78" type="priority"/>
    <node id="Xmm" x="-8.06" y="5.64" type="priority"/>
    <node id="Ap0" x="-192.97" y="-17.50" type="dead_end"/>
    <node id="Ap1" x="189.73" y="5.07" type="dead_end"/>
    <node id="Am0" x="239.41" y="20.24" type="dead_end"/>
    <node id="Am1" x="-236.17" y="-7.81" type="dead_end"/>
    <node id="Bp0" x="-46.60" y="-215.58" type="dead_end"/>
    <node id="Bp1" x="65.95" y="216.73" type="dead_end"/>
    <node id="Bm0" x="38.09" y="182.91" type="dead_end"/>
    <node id="Bm1" x="-57.45" y="-184.06" type="dead_end"/>
</nodes>
