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

import itertools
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
    edges = np.roll(corners, -1, axis=0) - corners
    normals = np.column_stack((edges[:, 1], -edges[:, 0]))
    return normals[:2] / np.linalg.norm(normals[:2], axis=1, keepdims=True)


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    w = np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + w * ab)))


def signed_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Signed distance (m) between two rectangles given by their corners: positive apart, negative = depth."""
    overlaps = []
    for axis in np.vstack((_axes(a), _axes(b))):
        pa, pb = a @ axis, b @ axis
        overlaps.append(min(pa.max(), pb.max()) - max(pa.min(), pb.min()))
    if min(overlaps) <= 0:
        best = np.inf
        for p_set, q_set in ((a, b), (b, a)):
            for p in p_set:
                for k in range(4):
                    best = min(best, _point_segment(p, q_set[k], q_set[(k + 1) % 4]))
        return best
    return -min(overlaps)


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
    rects = corners(geometry, xy)
    centres = np.array([r.mean(axis=0) for r in rects])
    reach = np.array([np.linalg.norm(r[0] - r[2]) / 2 for r in rects])
    best = (np.inf, (-1, -1))
    for i, j in itertools.combinations(range(len(rects)), 2):
        if j == i + 1 or np.linalg.norm(centres[i] - centres[j]) > reach[i] + reach[j] + 0.5:
            continue
        d = signed_distance(rects[i], rects[j])
        if d < best[0]:
            best = (d, (i, j))
    return best
