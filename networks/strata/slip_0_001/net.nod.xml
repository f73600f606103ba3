<!-- netgen strata slip_0_001: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="178.79" y="-169.47" type="dead_end"/>
    <node id="A1" x="125.62" y="171.70" type="dead_end"/>
    <node id="A2i" x="-137.76" y="138.15" type="dead_end"/>
    <node id="F" x="-13.54" y="15.93" type="priority"/>
    <node id="A2o" x="-135.62" y="140.25" type="dead_end"/>
    <node id="A2f" x="-85.49" y="174.62" type="dead_end"/>
</nodes>
