<!-- netgen strata slip_0_006: close_exits, nodes C,F -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0i" x="-194.69" y="5.73" type="dead_end"/>
    <node id="F" x="-21.23" y="2.29" type="priority"/>
    <node id="A0o" x="-194.58" y="8.73" type="dead_end"/>
    <node id="A0f" x="-160.54" y="105.66" type="dead_end"/>
    <node id="A1" x="-69.26" y="-156.34" type="dead_end"/>
    <node id="A2" x="213.93" y="-22.93" type="dead_end"/>
</nodes>
