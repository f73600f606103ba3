<!-- netgen strata slip_0_010: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="-197.14" y="-149.65" type="dead_end"/>
    <node id="F" x="-18.96" y="-12.34" type="priority"/>
    <node id="A0o" x="-198.94" y="-147.24" type="dead_end"/>
    <node id="A0f" x="-242.76" y="-34.83" type="dead_end"/>
    <node id="A1" x="100.58" y="-181.81" type="dead_end"/>
    <node id="A2" x="202.91" y="92.52" type="dead_end"/>
    <node id="A3" x="-90.94" y="166.25" type="dead_end"/>
</nodes>
