<!-- netgen synth roundabout_0_022: roundabout, nodes B1d,B1m,B3d,B3m,R0,R1,R2,R3 -->
<nodes>
    <node id="R0" x="13.50" y="6.41" type="priority"/>
    <node id="R1" x="2.15" y="14.79" type="priority"/>
    <node id="R2" x="-13.95" y="5.37" type="priority"/>
    <node id="R3" x="-2.86" y="-14.67" type="priority"/>
    <node id="A0" x="196.77" y="176.32" type="dead_end"/>
    <node id="A1" x="107.71" y="250.07" type="dead_end"/>
    <node id="A2" x="-174.02" y="65.96" type="dead_end"/>
    <node id="A3" x="-119.00" y="-178.40" type="dead_end"/>
    <node id="B1d" x="16.48" y="46.72" type="priority"/>
    <node id="B1m" x="-46.68" y="17.76" type="priority"/>
    <node id="B3d" x="-23.11" y="-43.22" type="priority"/>
    <node id="B3m" x="39.17" y="30.20" type="priority"/>
</nodes>
