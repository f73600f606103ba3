<!-- netgen synth roundabout_0_010: roundabout, nodes R0,R1,R2,R3,R4,R5 -->
<edges>
    <edge id="ring0" from="R0" to="R1" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="18.37,15.19 15.61,18.02 12.42,20.35 8.89,22.12 5.12,23.28 1.21,23.81 -2.74,23.68 -6.61,22.90 -10.30,21.50 -13.71,19.50 -16.74,16.97 -19.31,13.98 -21.35,10.60 -22.81,6.93 -23.64,3.06 -23.82,-0.88 -23.35,-4.80"/>
    <edge id="ring1" from="R1" to="R2" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="-23.35,-4.80 -22.33,-8.34 -20.78,-11.69 -18.73,-14.75 -16.23,-17.46 -13.34,-19.76"/>
    <edge id="ring2" from="R2" to="R3" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="-13.34,-19.76 -9.74,-21.76 -5.85,-23.11 -1.78,-23.77 2.34,-23.72"/>
    <edge id="ring3" from="R3" to="R4" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="2.34,-23.72 5.64,-23.16 8.82,-22.15 11.83,-20.69 14.61,-18.83 17.10,-16.60"/>
    <edge id="ring4" from="R4" to="R5" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="17.10,-16.60 19.34,-13.94 21.17,-10.97 22.54,-7.77 23.43,-4.40 23.82,-0.94"/>
    <edge id="ring5" from="R5" to="R0" numLanes="2" speed="6.90" priority="3" width="3.44" spreadType="center" shape="23.82,-0.94 23.70,2.54 23.08,5.96 21.97,9.26 20.39,12.35 18.37,15.19"/>
    <edge id="A0_in" from="A0" to="R0" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="118.27,173.24 18.37,15.19"/>
    <edge id="A0_out" from="R0" to="A0" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="18.37,15.19 118.27,173.24"/>
    <edge id="A1_in" from="A1" to="R1" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="-208.04,-9.95 -23.35,-4.80"/>
    <edge id="A1_out" from="R1" to="A1" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="-23.35,-4.80 -208.04,-9.95"/>
    <edge id="A2_in" from="A2" to="R2" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="-101.27,-180.03 -13.34,-19.76"/>
    <edge id="A2_out" from="R2" to="A2" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="-13.34,-19.76 -101.27,-180.03"/>
    <edge id="A3_in" from="A3" to="R3" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="94.37,-227.24 2.34,-23.72"/>
    <edge id="A3_out" from="R3" to="A3" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="2.34,-23.72 94.37,-227.24"/>
    <edge id="A4_in" from="A4" to="R4" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="188.69,-104.51 17.10,-16.60"/>
    <edge id="A4_out" from="R4" to="A4" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="17.10,-16.60 188.69,-104.51"/>
    <edge id="A5_in" from="A5" to="R5" numLanes="1" speed="14.01" priority="1" width="3.44" spreadType="right" shape="191.06,-59.50 23.82,-0.94"/>
    <edge id="A5_out" from="R5" to="A5" numLanes="2" speed="14.01" priority="1" width="3.44" spreadType="right" shape="23.82,-0.94 191.06,-59.50"/>
    <roundabout nodes="R0 R1 R2 R3 R4 R5" edges="ring0 ring1 ring2 ring3 ring4 ring5"/>
</edges>
