"""An exact signed distance between two rectangles in the plane, in plain numpy.

Independent of MuJoCo: separating axes (the four edge normals) decide
whether two rectangles overlap. Apart, their distance is the smallest
vertex-to-edge distance (two convex polygons that do not meet are closest at
a vertex of one and an edge of the other). Overlapping, the signed distance is
minus the penetration depth: the smallest overlap of their projections on the
four edge normals (the minimum translation distance of two convex polygons is
along one of their edge normals).
"""

from __future__ import annotations

import math

import numpy as np


def bench_corners(front_xy, angle_rad: float, front_reach: float, rear_reach: float, handle_distance: float,
                  half_width: float) -> np.ndarray:
    """Corners (counter-clockwise, shape (4, 2)) of a bench whose front handle is at ``front_xy``.

    The bench axis points from the rear handle to the front one at ``angle_rad``;
    the board reaches ``front_reach`` beyond the front handle and ``rear_reach``
    beyond the rear one (``handle_distance`` behind the front one), and
    ``half_width`` to each side (m).
    """
    u = np.array([np.cos(angle_rad), np.sin(angle_rad)])
    n = np.array([-u[1], u[0]])
    f = np.asarray(front_xy, dtype=float)
    ahead, behind = f + front_reach * u, f - (handle_distance + rear_reach) * u
    return np.array([behind - half_width * n, ahead - half_width * n, ahead + half_width * n,
                     behind + half_width * n])


def _axes(corners: np.ndarray) -> np.ndarray:
    """The unit normals of the first two edges of each rectangle, shape (..., 2, 2)."""
    edges = np.roll(corners, -1, axis=-2) - corners
    normals = np.stack((edges[..., 1], -edges[..., 0]), axis=-1)[..., :2, :]
    return normals / np.linalg.norm(normals, axis=-1, keepdims=True)


def _point_segments(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points p to segments ab (broadcast over leading axes, last axis the plane)."""
    ab = b - a
    w = np.clip(np.sum((p - a) * ab, axis=-1) / np.sum(ab * ab, axis=-1), 0.0, 1.0)
    return np.linalg.norm(p - (a + w[..., None] * ab), axis=-1)


def signed_distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Signed distances (m) of rectangle pairs given by their corners, shape (P, 4, 2) each: positive apart,
    negative = minus the penetration depth; shape (P,)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    axes = np.concatenate((_axes(a), _axes(b)), axis=-2)                    # (P, 4, 2)
    pa, pb = np.einsum("pkx,pax->pak", a, axes), np.einsum("pkx,pax->pak", b, axes)   # (P, axis, corner)
    overlap = np.minimum(pa.max(-1), pb.max(-1)) - np.maximum(pa.min(-1), pb.min(-1))
    apart = np.full(len(a), np.inf)
    for p_set, q_set in ((a, b), (b, a)):
        ends = np.roll(q_set, -1, axis=-2)
        # Every corner of p_set against every edge of q_set: (P, corner, edge).
        d = _point_segments(p_set[:, :, None, :], q_set[:, None, :, :], ends[:, None, :, :])
        apart = np.minimum(apart, d.min(axis=(1, 2)))
    return np.where(overlap.min(-1) <= 0, apart, -overlap.min(-1))


def signed_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Signed distance (m) between two rectangles given by their corners: positive apart, negative = depth."""
    return float(signed_distances(np.asarray(a)[None], np.asarray(b)[None])[0])


def corners(geometry, xy: np.ndarray) -> list[np.ndarray]:
    """Corners of every bench whose handles are at ``xy`` (shape (handles, 2), m)."""
    out = []
    for k in range(geometry.benches):
        front, rear = xy[k], xy[k + 1]
        angle = math.atan2(front[1] - rear[1], front[0] - rear[0])
        out.append(bench_corners(front, angle, geometry.front_reach_m[k], geometry.rear_reach_m[k],
                                 geometry.handle_distance_m[k], geometry.half_width_m[k]))
    return out


def min_clearance(geometry, xy: np.ndarray) -> tuple[float, tuple[int, int]]:
    """Smallest exact distance (m) over non-neighbour benches, and the 0-based pair."""
    rects = np.array(corners(geometry, xy))
    centres = rects.mean(axis=1)
    reach = np.linalg.norm(rects[:, 0] - rects[:, 2], axis=-1) / 2
    i, j = np.triu_indices(len(rects), k=2)
    near = np.linalg.norm(centres[i] - centres[j], axis=-1) <= reach[i] + reach[j] + 0.5
    i, j = i[near], j[near]
    if i.size == 0:
        return np.inf, (-1, -1)
    d = signed_distances(rects[i], rects[j])
    k = int(np.argmin(d))
    return float(d[k]), (int(i[k]), int(j[k]))
