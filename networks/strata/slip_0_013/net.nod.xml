<!-- netgen strata slip_0_013: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-240.88" y="65.15" type="dead_end"/>
    <node id="A1" x="-23.03" y="-177.38" type="dead_end"/>
    <node id="A2" x="259.40" y="-7.79" type="dead_end"/>
    <node id="A3i" x="54.97" y="185.78" type="dead_end"/>
    <node id="F" x="8.41" y="22.50" type="priority"/>
    <node id="A3o" x="57.84" y="184.91" type="dead_end"/>
    <node id="A3f" x="131.92" y="138.98" type="dead_end"/>
</nodes>
