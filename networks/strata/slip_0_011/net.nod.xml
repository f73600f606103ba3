<!-- netgen strata slip_0_011: close_exits, nodes C,D,M -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="100.84" y="-166.62" type="dead_end"/>
    <node id="A1" x="226.41" y="103.26" type="dead_end"/>
    <node id="A2i" x="-102.87" y="225.87" type="dead_end"/>
    <node id="D" x="-24.85" y="50.83" type="priority"/>
    <node id="A2o" x="-99.21" y="227.49" type="dead_end"/>
    <node id="A3i" x="-178.64" y="-71.04" type="dead_end"/>
    <node id="A3o" x="-179.73" y="-68.24" type="dead_end"/>
    <node id="M" x="-16.42" y="2.86" type="priority"/>
    <node id="SL" x="-182.31" y="-61.61" type="dead_end"/>
</nodes>
