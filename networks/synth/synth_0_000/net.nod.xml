<!-- netgen synth synth_0_000: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0i" x="127.25" y="225.88" type="dead_end"/>
    <node id="A0o" x="129.69" y="223.77" type="dead_end"/>
    <node id="A1" x="-204.46" y="44.28" type="dead_end"/>
    <node id="A2" x="185.71" y="-213.84" type="dead_end"/>
    <node id="A3" x="282.26" y="50.85" type="dead_end"/>
</nodes>
