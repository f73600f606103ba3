<!-- netgen strata dualx_0_013: long_dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="25.23" y="23.43" type="priority"/>
    <node id="Xpm" x="35.41" y="-21.82" type="priority"/>
    <node id="Xmp" x="-35.41" y="21.82" type="priority"/>
    <node id="Xmm" x="-25.23" y="-23.43" type="priority"/>
    <node id="Ap0" x="75.89" y="-201.66" type="dead_end"/>
    <node id="Ap1" x="-15.25" y="203.27" type="dead_end"/>
    <node id="Am0" x="-85.79" y="245.63" type="dead_end"/>
    <node id="Am1" x="25.14" y="-247.24" type="dead_end"/>
    <node id="Bp0" x="276.16" y="30.09" type="dead_end"/>
    <node id="Bp1" x="-286.34" y="15.15" type="dead_end"/>
    <node id="Bm0" x="-278.65" y="-30.16" type="dead_end"/>
    <node id="Bm1" x="288.83" y="-15.09" type="dead_end"/>
</nodes>
