<!-- netgen strata slip_0_000: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="-212.87" y="-147.92" type="dead_end"/>
    <node id="A0o" x="-214.57" y="-145.44" type="dead_end"/>
    <node id="A1" x="88.76" y="-179.81" type="dead_end"/>
    <node id="A2i" x="128.46" y="140.36" type="dead_end"/>
    <node id="D" x="36.84" y="42.34" type="priority"/>
    <node id="A2o" x="131.39" y="137.63" type="dead_end"/>
    <node id="M" x="-13.09" y="2.05" type="priority"/>
    <node id="SL" x="-218.87" y="-139.18" type="dead_end"/>
</nodes>
