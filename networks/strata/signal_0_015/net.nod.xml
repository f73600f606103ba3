<!-- netgen strata signal_0_015: large_signalised, nodes C -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0o" x="-193.24" y="149.46" type="dead_end"/>
    <node id="A0i" x="-196.42" y="145.25" type="dead_end"/>
    <node id="A1o" x="-147.28" y="-234.42" type="dead_end"/>
    <node id="A1i" x="-143.36" y="-236.84" type="dead_end"/>
    <node id="A2o" x="196.27" y="-226.32" type="dead_end"/>
    <node id="A2i" x="200.49" y="-222.59" type="dead_end"/>
    <node id="A3o" x="163.17" y="184.96" type="dead_end"/>
    <node id="A3i" x="161.66" y="186.27" type="dead_end"/>
</nodes>
