<!-- netgen synth synth_0_023: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-135.44" y="238.76" type="dead_end"/>
    <node id="A1" x="-237.40" y="-164.63" type="dead_end"/>
    <node id="A2" x="220.79" y="-140.61" type="dead_end"/>
    <node id="A3" x="250.57" y="43.37" type="dead_end"/>
</nodes>
