"""White perception noise on recorded positions and headings: the training augmentation (intent.augment)
and the robustness study's noisy variant (intent.studies.robustness) draw it the same way."""

from __future__ import annotations

import numpy as np

from netgen.geometry import wrap_angle


def add_noise(xy_m: np.ndarray, heading_rad: np.ndarray, rng: np.random.Generator, *,
              position_sigma_m: float | np.ndarray, heading_sigma_rad: float | np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """White Gaussian noise on (N, 2) positions and (N,) headings (wrapped); sigma 0 leaves them as they are.

    A sigma may be an array that broadcasts against the noise: (N, 1) for positions, (N,) for headings."""
    n = len(xy_m)
    xy = np.asarray(xy_m, dtype=float) + rng.normal(0.0, position_sigma_m, size=(n, 2))
    heading = wrap_angle(np.asarray(heading_rad, dtype=float) + rng.normal(0.0, heading_sigma_rad, size=n))
    return xy, heading
