"""simgen: randomized libsumo traffic over intersection networks, written as labelled trajectory datasets."""
