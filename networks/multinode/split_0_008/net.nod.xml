<!-- netgen synth split_0_008: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="13.84" y="2.23" type="priority"/>
    <node id="Xpm" x="8.35" y="-12.01" type="priority"/>
    <node id="Xmp" x="-8.35" y="12.01" type="priority"/>
    <node id="Xmm" x="-13.84" y="-2.23" type="priority"/>
    <node id="Ap0" x="-80.76" y="-243.04" type="dead_end"/>
    <node id="Ap1" x="102.96" y="233.25" type="dead_end"/>
    <node id="Am0" x="71.25" y="218.39" type="dead_end"/>
    <node id="Am1" x="-93.45" y="-208.61" type="dead_end"/>
    <node id="Bp0" x="179.35" y="-70.71" type="dead_end"/>
    <node id="Bp1" x="-173.86" y="84.95" type="dead_end"/>
    <node id="Bm0" x="-180.46" y="71.20" type="dead_end"/>
    <node id="Bm1" x="174.97" y="-85.44" type="dead_end"/>
</nodes>
