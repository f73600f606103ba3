<!-- netgen synth synth_0_060: layout irregular, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="256.53" y="12.58" type="dead_end"/>
    <node id="A1" x="242.60" y="50.08" type="dead_end"/>
    <node id="A2" x="-146.16" y="195.88" type="dead_end"/>
    <node id="A3" x="-183.56" y="-161.21" type="dead_end"/>
    <node id="A4" x="-19.14" y="-227.70" type="dead_end"/>
</nodes>
