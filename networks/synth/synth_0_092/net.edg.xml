<!-- netgen synth synth_0_092: layout cross, control allway_stop -->
<edges>
    <edge id="A0_in" from="A0" to="C" numLanes="4" speed="15.46" priority="3" width="3.09" spreadType="right" shape="-206.31,-185.89 0.00,-0.00"/>
    <edge id="A0_out" from="C" to="A0" numLanes="2" speed="15.46" priority="3" width="3.09" spreadType="right" shape="0.00,-0.00 -206.31,-185.89"/>
    <edge id="A1_in" from="A1" to="C" numLanes="4" speed="8.67" priority="1" width="3.10" spreadType="right" shape="110.47,-182.12 0.00,0.00"/>
    <edge id="A1_out" from="C" to="A1" numLanes="2" speed="8.67" priority="1" width="3.10" spreadType="right" shape="0.00,0.00 110.47,-182.12"/>
    <edge id="A2_in" from="A2" to="C" numLanes="2" speed="14.99" priority="3" width="3.46" spreadType="center" shape="138.33,209.05 136.22,204.74 134.02,200.25 131.83,195.76 129.63,191.27 127.43,186.78 125.23,182.29 123.03,177.80 120.84,173.31 118.64,168.82 116.44,164.33 114.24,159.83 112.04,155.34 109.85,150.85 107.65,146.36 105.45,141.87 103.25,137.38 101.05,132.89 98.85,128.40 96.66,123.91 94.46,119.42 92.26,114.93 90.06,110.43 87.86,105.94 85.67,101.45 83.47,96.96 81.27,92.47 79.07,87.98 76.87,83.49 74.68,79.00 74.41,78.46 72.42,74.53 70.03,70.14 67.51,65.83 64.85,61.59 62.07,57.44 59.15,53.38 56.11,49.41 52.95,45.53 49.67,41.76 46.28,38.09 42.77,34.53 39.15,31.07 35.43,27.74 31.61,24.52 28.32,21.90 27.69,21.41 23.73,18.35 19.78,15.30 15.82,12.24 11.87,9.18 7.91,6.12 3.96,3.06 0.00,0.00"/>
    <edge id="A3_in" from="A3i" to="C" numLanes="1" speed="9.02" priority="1" width="3.45" spreadType="right" shape="-167.16,216.10 -1.00,-0.76"/>
    <edge id="A3_out" from="C" to="A3o" numLanes="1" speed="9.02" priority="1" width="3.45" spreadType="right" shape="1.00,0.76 -165.17,217.62"/>
</edges>
