"""Optional perception noise on recorded states: what a tracker would report instead of the truth.

White Gaussian noise on the centre position and heading, and frames that go missing with
probability `drop_prob` (never a trajectory's first or last frame, so its extent is kept). The
clean values stay in the `*_true` columns; a missing frame is a missing row, and `frame` keeps
counting the sensor clock, so the gap is visible.
"""

from __future__ import annotations

import numpy as np

from netgen.geometry import wrap_angle
from simgen.config import NoiseConfig


def perceive(xy_m: np.ndarray, heading_rad: np.ndarray, first_of_trajectory: np.ndarray,
             last_of_trajectory: np.ndarray, cfg: NoiseConfig, rng: np.random.Generator
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Noisy (N, 2) positions, (N,) headings, and the (N,) mask of frames kept (True = observed)."""
    if not cfg.enabled:
        return xy_m, heading_rad, np.ones(len(xy_m), dtype=bool)
    n = len(xy_m)
    noisy_xy = xy_m + rng.normal(0.0, cfg.position_std_m, size=(n, 2))
    noisy_heading = wrap_angle(heading_rad + rng.normal(0.0, cfg.heading_std_rad, size=n))
    keep = (rng.random(n) >= cfg.drop_prob) | first_of_trajectory | last_of_trajectory
    return noisy_xy, noisy_heading, keep
