<!-- netgen synth synth_0_056: layout cross, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="-186.49" y="64.40" type="dead_end"/>
    <node id="A1" x="15.79" y="-214.02" type="dead_end"/>
    <node id="A2" x="210.85" y="-160.28" type="dead_end"/>
    <node id="A3i" x="56.61" y="269.22" type="dead_end"/>
    <node id="A3o" x="60.51" y="268.37" type="dead_end"/>
</nodes>
