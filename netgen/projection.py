"""Geographic (lat/lon) to metric map coordinates: transverse Mercator, as Lanelet2's UtmProjector.

INTERACTION and SinD maps place their nodes around lat/lon (0, 0) so that a UTM projection with its
origin at (0, 0) (zone 31, central meridian 3 deg E) reproduces the track files' x/y; georeferenced
maps (Karlsruhe) are projected about their own centroid instead. Krüger's series to third order in
the WGS84 third flattening: sub-millimetre at the extents of one intersection.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
UTM_K0 = 0.9996

_N = WGS84_F / (2.0 - WGS84_F)
_A_RECT_M = WGS84_A_M / (1.0 + _N) * (1.0 + _N**2 / 4.0 + _N**4 / 64.0)
_ALPHA = (_N / 2 - 2 * _N**2 / 3 + 5 * _N**3 / 16, 13 * _N**2 / 48 - 3 * _N**3 / 5, 61 * _N**3 / 240)
_E = np.sqrt(WGS84_F * (2.0 - WGS84_F))


@dataclass(frozen=True)
class TransverseMercator:
    """Transverse Mercator about `central_meridian_deg`, offset so that (origin_lat, origin_lon) -> (0, 0)."""

    central_meridian_deg: float
    origin_lat_deg: float
    origin_lon_deg: float
    scale: float = UTM_K0

    @classmethod
    def utm_at(cls, origin_lat_deg: float, origin_lon_deg: float) -> "TransverseMercator":
        """The UTM zone containing the origin, as lanelet2.projection.UtmProjector(Origin(lat, lon))."""
        zone = int(np.floor((origin_lon_deg + 180.0) / 6.0)) % 60 + 1
        return cls(-183.0 + 6.0 * zone, origin_lat_deg, origin_lon_deg)

    @classmethod
    def local_at(cls, origin_lat_deg: float, origin_lon_deg: float) -> "TransverseMercator":
        """A true-scale projection centred on the origin (for georeferenced maps)."""
        return cls(origin_lon_deg, origin_lat_deg, origin_lon_deg, scale=1.0)

    def _raw(self, lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
        phi = np.radians(np.asarray(lat_deg, dtype=float))
        dlam = np.radians(np.asarray(lon_deg, dtype=float) - self.central_meridian_deg)
        t = np.sinh(np.arctanh(np.sin(phi)) - _E * np.arctanh(_E * np.sin(phi)))
        xi = np.arctan2(t, np.cos(dlam))
        eta = np.arctanh(np.sin(dlam) / np.sqrt(1.0 + t**2))
        x = eta.copy()
        y = xi.copy()
        for j, a in enumerate(_ALPHA, start=1):
            x += a * np.cos(2 * j * xi) * np.sinh(2 * j * eta)
            y += a * np.sin(2 * j * xi) * np.cosh(2 * j * eta)
        return self.scale * _A_RECT_M * np.stack([x, y], axis=-1)

    def forward(self, lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
        """(N,) lat/lon in degrees -> (N, 2) x east, y north in metres."""
        return self._raw(lat_deg, lon_deg) - self._raw(np.array(self.origin_lat_deg), np.array(self.origin_lon_deg))

    def inverse(self, xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, 2) metres -> lat, lon (N,) degrees, by Newton steps on `forward` (used to write maps)."""
        xy_m = np.atleast_2d(np.asarray(xy_m, dtype=float))
        m_per_deg = np.radians(1.0) * WGS84_A_M
        lat = self.origin_lat_deg + xy_m[:, 1] / m_per_deg
        lon = self.origin_lon_deg + xy_m[:, 0] / (m_per_deg * np.cos(np.radians(lat)))
        h = 1e-7
        for _ in range(6):
            f0 = self.forward(lat, lon)
            d_lat = (self.forward(lat + h, lon) - f0) / h  # [N, 2]
            d_lon = (self.forward(lat, lon + h) - f0) / h
            r = xy_m - f0
            det = d_lon[:, 0] * d_lat[:, 1] - d_lat[:, 0] * d_lon[:, 1]
            lon = lon + (r[:, 0] * d_lat[:, 1] - d_lat[:, 0] * r[:, 1]) / det
            lat = lat + (d_lon[:, 0] * r[:, 1] - r[:, 0] * d_lon[:, 1]) / det
        return lat, lon


@dataclass(frozen=True)
class ScaledMercator:
    """Spherical Mercator scaled by cos(origin_lat), offset so that the origin -> (0, 0): the TAF-BW frame.

    x = R*s*lon, y = R*s*ln(tan(pi/4 + lat/2)) with s = cos(origin_lat): true scale on the sphere along
    the origin's parallel, north up everywhere (no meridian convergence, unlike UTM)."""

    origin_lat_deg: float
    origin_lon_deg: float
    radius_m: float = WGS84_A_M

    def _scale_m(self) -> float:
        return self.radius_m * float(np.cos(np.radians(self.origin_lat_deg)))

    def _raw(self, lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
        phi = np.radians(np.asarray(lat_deg, dtype=float))
        lam = np.radians(np.asarray(lon_deg, dtype=float))
        return self._scale_m() * np.stack([lam, np.log(np.tan(np.pi / 4 + phi / 2))], axis=-1)

    def forward(self, lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
        """(N,) lat/lon in degrees -> (N, 2) x east, y north in metres."""
        return self._raw(lat_deg, lon_deg) - self._raw(np.array(self.origin_lat_deg), np.array(self.origin_lon_deg))

    def inverse(self, xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, 2) metres -> lat, lon (N,) degrees, in closed form."""
        xy_m = np.atleast_2d(np.asarray(xy_m, dtype=float))
        raw = xy_m + self._raw(np.array(self.origin_lat_deg), np.array(self.origin_lon_deg))
        lam, merc_y = raw[:, 0] / self._scale_m(), raw[:, 1] / self._scale_m()
        return np.degrees(2.0 * np.arctan(np.exp(merc_y)) - np.pi / 2), np.degrees(lam)


Projection = TransverseMercator | ScaledMercator  # anything with forward(lat, lon) -> xy and inverse(xy) -> lat, lon
