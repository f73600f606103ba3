<!-- netgen synth synth_0_001: layout irregular, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="-206.89" y="-79.98" type="dead_end"/>
    <node id="A0o" x="-208.43" y="-75.88" type="dead_end"/>
    <node id="A1" x="-132.52" y="-258.85" type="dead_end"/>
    <node id="A2" x="197.94" y="47.67" type="dead_end"/>
    <node id="A3i" x="-16.02" y="217.80" type="dead_end"/>
    <node id="A3o" x="-10.74" y="219.08" type="dead_end"/>
</nodes>
