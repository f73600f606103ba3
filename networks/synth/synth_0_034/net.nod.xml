<!-- netgen synth synth_0_034: layout staggered, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-111.21" y="206.60" type="dead_end"/>
    <node id="A1" x="-166.28" y="-104.01" type="dead_end"/>
    <node id="A2i" x="129.17" y="-179.21" type="dead_end"/>
    <node id="A2o" x="125.81" y="-181.58" type="dead_end"/>
    <node id="A3i" x="201.46" y="101.74" type="dead_end"/>
    <node id="A3o" x="203.32" y="98.41" type="dead_end"/>
</nodes>
