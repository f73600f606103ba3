<!-- netgen synth roundabout_0_014: roundabout, nodes R0,R1,R2 -->
<nodes>
    <node id="R0" x="0.71" y="23.69" type="priority"/>
    <node id="R1" x="-23.70" y="0.22" type="priority"/>
    <node id="R2" x="-9.55" y="-21.69" type="priority"/>
    <node id="A0" x="-6.64" y="222.84" type="dead_end"/>
    <node id="A1" x="-223.00" y="-83.40" type="dead_end"/>
    <node id="A2" x="-132.74" y="-229.91" type="dead_end"/>
</nodes>
