<!-- netgen synth synth_0_043: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="184.25" y="-231.28" type="dead_end"/>
    <node id="A1" x="99.14" y="181.60" type="dead_end"/>
    <node id="A2i" x="-150.89" y="209.04" type="dead_end"/>
    <node id="A2o" x="-146.98" y="211.81" type="dead_end"/>
    <node id="A3i" x="-116.68" y="-245.72" type="dead_end"/>
    <node id="A3o" x="-121.54" y="-243.35" type="dead_end"/>
</nodes>
