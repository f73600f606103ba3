<!-- netgen synth synth_0_013: layout cross, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="235.90" y="181.60" type="dead_end"/>
    <node id="A1i" x="-146.51" y="193.38" type="dead_end"/>
    <node id="A1o" x="-142.78" y="196.15" type="dead_end"/>
    <node id="A2i" x="-191.40" y="-187.61" type="dead_end"/>
    <node id="A2o" x="-194.30" y="-184.60" type="dead_end"/>
    <node id="A3" x="169.21" y="-227.84" type="dead_end"/>
</nodes>
