<!-- netgen strata slip_0_014: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="134.71" y="199.83" type="dead_end"/>
    <node id="A1" x="-165.85" y="103.53" type="dead_end"/>
    <node id="A2i" x="-138.83" y="-135.09" type="dead_end"/>
    <node id="F" x="-15.63" y="-12.90" type="priority"/>
    <node id="A2o" x="-140.91" y="-132.93" type="dead_end"/>
    <node id="A2f" x="-176.40" y="-78.12" type="dead_end"/>
    <node id="A3" x="124.19" y="-156.72" type="dead_end"/>
</nodes>
