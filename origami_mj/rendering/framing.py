"""Framing: a free camera that fits a set of points into the frame and follows them.

MuJoCo's free camera looks at ``lookat`` from ``distance`` along the direction given by
``azimuth`` and ``elevation`` (deg). :func:`fit_distance` is the smallest distance at
which every point projects inside ``fill`` of the half-width and half-height of the
frame; a tracking camera keeps that distance and moves ``lookat`` with the points'
centre, so a walking robot stays in the middle of the picture.
"""

from __future__ import annotations

import math

import numpy as np

CAMERA_PRESETS = {
    "iso": (60.0, -35.0),
    "front": (90.0, -20.0),
    "side": (0.0, -15.0),
    "top": (90.0, -89.0),
}
"""Named views: (azimuth, elevation), deg."""


def camera_axes(azimuth: float, elevation: float):
    """(forward, right, up) unit vectors of MuJoCo's free camera (angles in deg)."""
    a, e = math.radians(azimuth), math.radians(elevation)
    forward = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    up = np.array([-math.sin(e) * math.cos(a), -math.sin(e) * math.sin(a), math.cos(e)])
    return forward, np.cross(forward, up), up


def fit_distance(points, lookat, azimuth: float, elevation: float, fovy_deg: float,
                 aspect: float, fill: float = 0.85) -> float:
    """Smallest camera distance (m) that shows every point within ``fill`` of the frame.

    ``points`` (n, 3) m; ``lookat`` the point the camera aims at; ``fovy_deg`` the
    vertical field of view; ``aspect`` width / height; ``fill`` in (0, 1]: the fraction
    of the half-frame the farthest point may reach.
    """
    if not (0 < fill <= 1):
        raise ValueError(f"fill={fill!r} is invalid: must be in (0, 1]")
    f, r, u = camera_axes(azimuth, elevation)
    v = np.asarray(points, dtype=float).reshape(-1, 3) - np.asarray(lookat, dtype=float)
    ty = math.tan(math.radians(fovy_deg) / 2) * fill
    tx = ty * aspect
    need = np.maximum(np.abs(v @ r) / tx, np.abs(v @ u) / ty) - v @ f
    return float(max(need.max(), 1e-6))


def fit_view(points, azimuth: float, elevation: float, fovy_deg: float, aspect: float,
             fill: float = 0.9, iterations: int = 3):
    """(lookat, distance): the camera aims where the points' projection is centred in
    the frame and stands as close as :func:`fit_distance` allows."""
    x = np.asarray(points, dtype=float).reshape(-1, 3)
    lookat = (x.min(axis=0) + x.max(axis=0)) / 2
    f, r, u = camera_axes(azimuth, elevation)
    d = fit_distance(x, lookat, azimuth, elevation, fovy_deg, aspect, fill)
    for _ in range(iterations):
        v = x - (lookat - d * f)
        depth = v @ f
        sx, sy = (v @ r) / depth, (v @ u) / depth
        # move the aim by the projection's off-centre, then fit again
        lookat = lookat + d * ((sx.max() + sx.min()) / 2 * r + (sy.max() + sy.min()) / 2 * u)
        d = fit_distance(x, lookat, azimuth, elevation, fovy_deg, aspect, fill)
    return lookat, d


def auto_azimuth(points, offset: float = 0.0) -> float:
    """Azimuth (deg) that shows the points' longest horizontal axis across the frame,
    turned by ``offset`` deg (-90: looking along that axis)."""
    xy = np.asarray(points, dtype=float)[:, :2]
    xy = xy - xy.mean(axis=0)
    w, vecs = np.linalg.eigh(xy.T @ xy)
    if w.max() <= 1.05 * max(w.min(), 1e-300):
        # no clear long axis (a square sheet): the eigenvectors are then set by round-off,
        # which differs between BLAS builds and threads; take x, so every run frames alike
        long = np.array([1.0, 0.0])
    else:
        long = vecs[:, np.argmax(w)]
        # an eigenvector's sign is arbitrary: fix it, or the camera may look from behind
        if long[0] < -1e-12 or (abs(long[0]) <= 1e-12 and long[1] < 0):
            long = -long
    return float(np.degrees(np.arctan2(long[1], long[0])) + 90.0 + offset)


def parse_camera(camera: str) -> tuple[float, float]:
    """A preset name (:data:`CAMERA_PRESETS`) or ``'AZ,EL'`` in degrees -> (az, el)."""
    if camera in CAMERA_PRESETS:
        return CAMERA_PRESETS[camera]
    parts = str(camera).split(",")
    try:
        az, el = (float(s) for s in parts)
    except ValueError:
        raise ValueError(f"camera={camera!r} is invalid: must be one of "
                         f"{tuple(CAMERA_PRESETS)} or 'AZIMUTH,ELEVATION' in degrees") from None
    if not (math.isfinite(az) and math.isfinite(el) and -90 < el < 90):
        raise ValueError(f"camera={camera!r} is invalid: azimuth finite, elevation in "
                         "(-90, 90) deg")
    return az, el


def check_size(width, height, fps=None) -> None:
    """Raise ValueError unless width and height are positive integers (<= 8192 pixels)
    and ``fps`` (if given) is positive and finite."""
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 < v <= 8192:
            raise ValueError(f"{name}={v!r} is invalid: must be an integer in [1, 8192] "
                             "pixels")
    if fps is not None and not (isinstance(fps, (int, float)) and math.isfinite(fps)
                                and fps > 0):
        raise ValueError(f"fps={fps!r} is invalid: must be > 0 and finite")
