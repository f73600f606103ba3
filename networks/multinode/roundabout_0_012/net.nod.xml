<!-- netgen synth roundabout_0_012: roundabout, nodes B0d,B0m,B1d,B1m,B3d,B3m,B4d,B4m,R0,R1,R2,R3,R4 -->
<nodes>
    <node id="R0" x="12.33" y="19.08" type="priority"/>
    <node id="R1" x="-7.05" y="21.60" type="priority"/>
    <node id="R2" x="-17.05" y="-15.01" type="priority"/>
    <node id="R3" x="0.47" y="-22.71" type="priority"/>
    <node id="R4" x="16.48" y="-15.64" type="priority"/>
    <node id="A0" x="120.11" y="249.43" type="dead_end"/>
    <node id="A1" x="-118.24" y="236.40" type="dead_end"/>
    <node id="A2" x="-196.84" y="-143.53" type="dead_end"/>
    <node id="A3" x="98.41" y="-231.13" type="dead_end"/>
    <node id="A4" x="211.83" y="-97.55" type="dead_end"/>
    <node id="B0d" x="27.16" y="50.78" type="priority"/>
    <node id="B0m" x="-23.14" y="52.68" type="priority"/>
    <node id="B1d" x="-23.14" y="52.68" type="priority"/>
    <node id="B1m" x="-45.53" y="-35.36" type="priority"/>
    <node id="B3d" x="15.35" y="-54.39" type="priority"/>
    <node id="B3m" x="48.76" y="-29.17" type="priority"/>
    <node id="B4d" x="48.76" y="-29.17" type="priority"/>
    <node id="B4m" x="27.16" y="50.78" type="priority"/>
</nodes>
