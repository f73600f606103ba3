"""Real-world data into the shared dataset layout: Lanelet2 maps with INTERACTION tracks, and Argoverse 2.

`intent import interaction|av2` (intent.importers.cli); the map model comes from a lane graph
(lanegraph.py) that both sources fill, and tracks are labelled by map matching (matching.py).
"""
