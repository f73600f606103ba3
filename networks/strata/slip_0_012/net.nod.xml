<!-- netgen strata slip_0_012: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-97.48" y="-181.13" type="dead_end"/>
    <node id="A1i" x="218.92" y="-58.58" type="dead_end"/>
    <node id="F" x="22.73" y="-7.80" type="priority"/>
    <node id="A1o" x="218.13" y="-61.48" type="dead_end"/>
    <node id="A1f" x="153.72" y="-162.40" type="dead_end"/>
    <node id="A2" x="114.18" y="217.96" type="dead_end"/>
</nodes>
