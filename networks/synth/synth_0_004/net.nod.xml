<!-- netgen synth synth_0_004: layout irregular, control allway_stop -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="A0" x="64.55" y="236.93" type="dead_end"/>
    <node id="A1" x="-187.21" y="131.72" type="dead_end"/>
    <node id="A2i" x="-231.70" y="-131.13" type="dead_end"/>
    <node id="A2o" x="-234.50" y="-126.89" type="dead_end"/>
    <node id="A3" x="50.28" y="-208.94" type="dead_end"/>
    <node id="A4" x="248.96" y="-131.60" type="dead_end"/>
    <node id="A5" x="199.24" y="65.39" type="dead_end"/>
</nodes>
