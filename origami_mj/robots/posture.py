"""Posture of a sheet robot from its node positions: is it upright?

The z of the mean facet normal of a body's facets (the normals' sum, normalised) is 1 when
the sheet lies flat and upright, 0 on its side and negative when it has flipped. The
ground robots' envs end an episode on a fall or flip by it, and the design tasks fail an
evaluation that ends upside down.
"""

from __future__ import annotations

import numpy as np

__all__ = ["mean_normal_z"]


def mean_normal_z(x: np.ndarray, faces: np.ndarray) -> np.ndarray | float:
    """z of the unit mean facet normal of node positions ``x`` (nodes, 3), m, or of a
    stack of n bodies (n, nodes, 3); ``faces`` (nf, 3) counter-clockwise triangles.
    A float for one body, else (n,)."""
    x = np.asarray(x, dtype=float)
    one = x.ndim == 2
    xs = x[None] if one else x
    f = faces
    # coordinates first (3, n, nodes): every array below is contiguous, half the cost
    # of the same arithmetic on (n, facets, 3) slices
    xt = np.ascontiguousarray(np.moveaxis(xs, -1, 0))
    p = xt[:, :, f[:, 0]]
    a, b = xt[:, :, f[:, 1]] - p, xt[:, :, f[:, 2]] - p
    # the cross products written out (np.cross's axis handling cost more than the
    # arithmetic on these short arrays), each component summed over the facets
    nx = (a[1] * b[2] - a[2] * b[1]).sum(axis=1)
    ny = (a[2] * b[0] - a[0] * b[2]).sum(axis=1)
    nz = (a[0] * b[1] - a[1] * b[0]).sum(axis=1)
    z = nz / (np.sqrt(nx * nx + ny * ny + nz * nz) + 1e-300)
    return float(z[0]) if one else z
