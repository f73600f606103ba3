<!-- netgen synth synth_0_017: layout y, control priority -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="A0" x="201.50" y="-75.21" type="dead_end"/>
    <node id="A1i" x="148.25" y="248.78" type="dead_end"/>
    <node id="A1o" x="151.44" y="246.85" type="dead_end"/>
    <node id="A2" x="-227.89" y="-122.65" type="dead_end"/>
</nodes>
