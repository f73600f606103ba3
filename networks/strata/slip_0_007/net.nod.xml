<!-- netgen strata slip_0_007: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="A0i" x="-111.20" y="173.62" type="dead_end"/>
    <node id="F" x="-9.82" y="18.39" type="priority"/>
    <node id="A0o" x="-108.66" y="175.22" type="dead_end"/>
    <node id="A0f" x="-48.94" y="199.59" type="dead_end"/>
    <node id="A1" x="-168.65" y="-92.21" type="dead_end"/>
    <node id="A2" x="110.60" y="-207.36" type="dead_end"/>
    <node id="A3" x="148.52" y="102.36" type="dead_end"/>
</nodes>
