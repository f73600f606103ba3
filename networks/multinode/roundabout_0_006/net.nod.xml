<!-- netgen synth roundabout_0_006: roundabout, nodes B1d,B1m,B2d,B2m,R0,R1,R2 -->
<nodes>
    <node id="R0" x="-27.67" y="11.41" type="priority"/>
    <node id="R1" x="-21.88" y="-20.42" type="priority"/>
    <node id="R2" x="29.62" y="-4.28" type="priority"/>
    <node id="A0" x="-199.47" y="58.22" type="dead_end"/>
    <node id="A1" x="-97.58" y="-182.27" type="dead_end"/>
    <node id="A2" x="183.40" y="-79.76" type="dead_end"/>
    <node id="B1d" x="-36.71" y="-52.13" type="priority"/>
    <node id="B1m" x="61.04" y="-19.70" type="priority"/>
    <node id="B2d" x="61.04" y="-19.70" type="priority"/>
    <node id="B2m" x="-61.44" y="20.61" type="priority"/>
</nodes>
