<!-- netgen synth split_0_016: dual_crossing, nodes Xmm,Xmp,Xpm,Xpp -->
<nodes>
    <node id="Xpp" x="-6.66" y="9.86" type="allway_stop"/>
    <node id="Xpm" x="15.03" y="7.01" type="allway_stop"/>
    <node id="Xmp" x="-15.03" y="-7.01" type="allway_stop"/>
    <node id="Xmm" x="6.66" y="-9.86" type="allway_stop"/>
    <node id="Ap0" x="249.61" y="-23.78" type="dead_end"/>
    <node id="Ap1" x="-241.24" y="40.65" type="dead_end"/>
    <node id="Am0" x="-204.86" y="17.91" type="dead_end"/>
    <node id="Am1" x="196.49" y="-34.78" type="dead_end"/>
    <node id="Bp0" x="96.88" y="218.56" type="dead_end"/>
    <node id="Bp1" x="-118.57" y="-215.71" type="dead_end"/>
    <node id="Bm0" x="-76.53" y="-177.55" type="dead_end"/>
    <node id="Bm1" x="98.22" y="174.70" type="dead_end"/>
</nodes>
