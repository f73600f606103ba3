<!-- netgen strata slip_0_002: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-103.24" y="169.48" type="dead_end"/>
    <node id="A1i" x="-134.11" y="-158.69" type="dead_end"/>
    <node id="F" x="-15.02" y="-15.21" type="priority"/>
    <node id="A1o" x="-136.39" y="-156.74" type="dead_end"/>
    <node id="A1f" x="-179.38" y="-103.23" type="dead_end"/>
    <node id="A2" x="105.33" y="-152.25" type="dead_end"/>
    <node id="A3" x="141.75" y="144.99" type="dead_end"/>
</nodes>
