<!-- netgen strata slip_0_003: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="-33.36" y="176.89" type="dead_end"/>
    <node id="D" x="-13.16" y="62.81" type="priority"/>
    <node id="A0o" x="-29.42" y="177.59" type="dead_end"/>
    <node id="A1i" x="-183.06" y="-37.84" type="dead_end"/>
    <node id="A1o" x="-183.64" y="-34.90" type="dead_end"/>
    <node id="A2" x="38.06" y="-229.40" type="dead_end"/>
    <node id="M" x="-15.30" y="8.13" type="priority"/>
    <node id="SL" x="-185.48" y="-25.63" type="dead_end"/>
</nodes>
