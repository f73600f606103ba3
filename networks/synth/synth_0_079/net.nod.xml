<!-- netgen synth synth_0_079: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="215.20" y="-172.65" type="dead_end"/>
    <node id="A1" x="-118.76" y="163.71" type="dead_end"/>
    <node id="A2" x="258.07" y="64.06" type="dead_end"/>
</nodes>
