<!-- netgen synth synth_0_065: layout t, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="285.23" y="64.48" type="dead_end"/>
    <node id="A1" x="-121.73" y="-206.89" type="dead_end"/>
    <node id="A2i" x="-155.51" y="192.58" type="dead_end"/>
    <node id="A2o" x="-152.06" y="195.84" type="dead_end"/>
</nodes>
