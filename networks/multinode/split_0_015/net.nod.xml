<!-- netgen synth split_0_015: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="6.11" y="7.26" type="priority"/>
    <node id="Xpm" x="5.15" y="-11.81" type="priority"/>
    <node id="Xmp" x="-5.15" y="11.81" type="priority"/>
    <node id="Xmm" x="-6.11" y="-7.26" type="priority"/>
    <node id="Ap0" x="-3.84" y="-190.54" type="dead_end"/>
    <node id="Ap1" x="15.10" y="185.99" type="dead_end"/>
    <node id="Am0" x="4.28" y="199.32" type="dead_end"/>
    <node id="Am1" x="-15.54" y="-194.77" type="dead_end"/>
    <node id="Bp0" x="196.23" y="-69.52" type="dead_end"/>
    <node id="Bp1" x="-195.27" y="88.59" type="dead_end"/>
    <node id="Bm0" x="-234.03" y="84.79" type="dead_end"/>
    <node id="Bm1" x="233.07" y="-103.85" type="dead_end"/>
</nodes>
