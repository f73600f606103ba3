<!-- netgen synth split_0_006: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-4.22" y="11.90" type="priority"/>
    <node id="Xpm" x="7.93" y="10.46" type="priority"/>
    <node id="Xmp" x="-7.93" y="-10.46" type="priority"/>
    <node id="Xmm" x="4.22" y="-11.90" type="priority"/>
    <node id="Ap0" x="204.69" y="-12.74" type="dead_end"/>
    <node id="Ap1" x="-200.98" y="35.09" type="dead_end"/>
    <node id="Am0" x="-180.54" y="9.89" type="dead_end"/>
    <node id="Am1" x="176.83" y="-32.25" type="dead_end"/>
    <node id="Bp0" x="34.73" y="246.81" type="dead_end"/>
    <node id="Bp1" x="-46.89" y="-245.38" type="dead_end"/>
    <node id="Bm0" x="-23.95" y="-181.78" type="dead_end"/>
    <node id="Bm1" x="36.10" y="180.34" type="dead_end"/>
</nodes>
