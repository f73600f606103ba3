<!-- netgen strata slip_0_005: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0" x="164.84" y="104.85" type="dead_end"/>
    <node id="A1" x="-159.35" y="202.59" type="dead_end"/>
    <node id="A2i" x="-163.37" y="-159.44" type="dead_end"/>
    <node id="F" x="-17.94" y="-15.20" type="priority"/>
    <node id="A2o" x="-165.45" y="-157.28" type="dead_end"/>
    <node id="A2f" x="-208.88" y="-89.29" type="dead_end"/>
</nodes>
