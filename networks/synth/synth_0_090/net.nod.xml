<!-- netgen synth synth_0_090: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-113.76" y="166.51" type="dead_end"/>
    <node id="A1" x="-130.90" y="-253.50" type="dead_end"/>
    <node id="A2" x="209.26" y="-79.91" type="dead_end"/>
</nodes>
