<!-- netgen strata slip_0_008: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="167.55" y="37.64" type="dead_end"/>
    <node id="A0o" x="168.18" y="34.71" type="dead_end"/>
    <node id="A1" x="-36.55" y="230.63" type="dead_end"/>
    <node id="A2" x="-247.46" y="-45.12" type="dead_end"/>
    <node id="A3i" x="92.13" y="-240.46" type="dead_end"/>
    <node id="D" x="20.62" y="-49.38" type="priority"/>
    <node id="A3o" x="88.38" y="-241.87" type="dead_end"/>
    <node id="M" x="17.32" y="-9.22" type="priority"/>
    <node id="SL" x="170.54" y="23.80" type="dead_end"/>
</nodes>
