<!-- netgen synth synth_0_040: layout cross, control right_before_left -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="right_before_left"/>
    <node id="A0" x="-262.38" y="-22.31" type="dead_end"/>
    <node id="A1" x="122.67" y="-246.46" type="dead_end"/>
    <node id="A2i" x="183.63" y="161.13" type="dead_end"/>
    <node id="A2o" x="185.51" y="158.97" type="dead_end"/>
    <node id="A3" x="-164.51" y="141.20" type="dead_end"/>
</nodes>
