"""Geometric bounds of the clearance scan: how far the boards reach from the centre, and how fast
any pair distance can change.

Distances are invariant under a common rigid motion, so the rate of change
of the distance between benches i and j is bounded by the speed of one
board's points in the other's frame: with each bench's planar twist written
as a rotation omega about the spiral centre plus a translation c (its
velocity field at the centre), |d'_ij| <= |c_i| + |c_j| + |omega_i - omega_j|
R_i, R_i the radius of bench i's farthest corner.
"""

from __future__ import annotations

import numpy as np

from dragon_mj.kinematics.benches import board_corner_xy, board_frame
from dragon_mj.driver.sim import BenchPoses


def bench_extents(geometry, xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest distance (m) from the spiral centre to each board.

    Args:
      geometry: the dragon's geometry.
      xy_m: handle centres (m), shape (K+1, T, 2).

    Returns:
      (rho_min, rho_max), each shape (K, T).
    """
    k = xy_m.shape[0] - 1
    front, rear = xy_m[:-1], xy_m[1:]
    unit, length = board_frame(front, rear)
    ux, uy = unit[..., 0], unit[..., 1]
    fr = geometry.front_reach_m[:k, None]
    rr = geometry.rear_reach_m[:k, None]
    hw = geometry.half_width_m[:k, None]
    rho_max = np.zeros(length.shape)
    for x, y in board_corner_xy(front, rear, unit, fr, rr, hw):
        np.maximum(rho_max, np.hypot(x, y), out=rho_max)
    # The centre in the bench's frame (from the rear handle, along and across the axis).
    ox, oy = -rear[..., 0], -rear[..., 1]
    along = ox * ux + oy * uy
    across = oy * ux - ox * uy
    out_along = np.maximum(0.0, np.maximum(along - (length + fr), -rr - along))
    out_across = np.maximum(0.0, np.abs(across) - hw)
    return np.hypot(out_along, out_across), rho_max


def board_twists(geometry, xy_m: np.ndarray, velocity_mps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each board's angular velocity (rad/s) and the largest speed of any of its points (m/s), from its
    handles' positions and velocities.

    The speed is the front handle's plus the rotation's at the board point farthest from it.

    Args:
      geometry: the dragon's geometry.
      xy_m, velocity_mps: handle centres (m) and velocities (m/s), each shape (K+1, T, 2).

    Returns:
      (omega, point_speed), each shape (K, T).
    """
    k = xy_m.shape[0] - 1
    axis = xy_m[:-1] - xy_m[1:]
    daxis = velocity_mps[:-1] - velocity_mps[1:]
    omega = (axis[..., 0] * daxis[..., 1] - axis[..., 1] * daxis[..., 0]) / np.sum(axis * axis, axis=-1)
    d, fr, rr, hw = (geometry.handle_distance_m[:k], geometry.front_reach_m[:k], geometry.rear_reach_m[:k],
                     geometry.half_width_m[:k])
    reach = np.maximum(np.hypot(d + rr, hw), np.hypot(fr, hw))
    vf = velocity_mps[:-1]
    return omega, np.hypot(vf[..., 0], vf[..., 1]) + np.abs(omega) * reach[:, None]


def rate_bound(geometry, xy_m: np.ndarray, poses: BenchPoses, horizon_s, fronts: int | None = None) -> np.ndarray:
    """Bound on |d/dt| of every non-neighbour pair distance that can reach contact (m/s), shape (T,); with
    ``fronts``, of the pairs whose front bench is among the first ``fronts`` only.

    For benches i < j - 1: |d'_ij| <= |c_i| + |c_j| + |omega_i - omega_j| * R_i,
    where omega is a bench's angular velocity, c its velocity field at the
    spiral centre and R_i the radius of bench i's farthest corner (plus its
    radial drift over ``horizon_s``). Only pairs whose radial extents can meet
    within ``horizon_s`` count (the extents move at most |c| per second); the
    spread of omega over those j is bounded with prefix and suffix extrema
    over supersets of that window, exact where omega is monotone along the chain.

    Args:
      geometry: the dragon's geometry.
      xy_m: handle centres (m), shape (N+1, T, 2).
      poses: the benches' poses and twists at those moments (with velocities).
      horizon_s: length of the intervals the bound must cover (s), one or one per moment.
      fronts: bound only the pairs (i, j) with i < ``fronts`` (all pairs when None).
    """
    omega = poses.omega_radps
    k, t = omega.shape
    ox, oy = poses.origin_m[..., 0], poses.origin_m[..., 1]
    cx = poses.linear_mps[..., 0] + omega * oy
    cy = poses.linear_mps[..., 1] - omega * ox
    c_max = np.hypot(cx, cy).max(axis=0)
    horizon_s = np.broadcast_to(np.asarray(horizon_s, dtype=float), c_max.shape)
    rho_min, rho_max = bench_extents(geometry, xy_m)
    reach = 2.0 * c_max * horizon_s
    # j is a candidate partner of i (j >= i + 2) only if rho_min_j <= rho_max_i + reach;
    # every such j lies below J_i, the first index from which all rho_min exceed it.
    suffix_min_rho = np.minimum.accumulate(rho_min[::-1], axis=0)[::-1]
    span = float(np.max(rho_max) + np.max(reach) + 1.0)
    offset = np.arange(t) * 4.0 * span
    flat = (suffix_min_rho.T + offset[:, None]).ravel()
    query = (rho_max.T + (reach + offset)[:, None] + 1e-9).ravel()
    stop = (np.searchsorted(flat, query, side="right").reshape(t, k) - (np.arange(t) * k)[:, None]).T
    index = np.arange(k)[:, None]
    has = stop > index + 2
    first = np.minimum(index + 2, k - 1) + np.zeros((1, t), dtype=int)
    last = np.clip(stop - 1, 0, k - 1)
    cols = np.arange(t)[None, :]
    suf_min = np.minimum.accumulate(omega[::-1], axis=0)[::-1]
    suf_max = np.maximum.accumulate(omega[::-1], axis=0)[::-1]
    pre_min = np.minimum.accumulate(omega, axis=0)
    pre_max = np.maximum.accumulate(omega, axis=0)
    lo = np.maximum(suf_min[first, cols], pre_min[last, cols])
    hi = np.minimum(suf_max[first, cols], pre_max[last, cols])
    spread = np.where(has, np.maximum(np.maximum(omega - lo, hi - omega), 0.0), 0.0)
    lever = rho_max + (c_max * horizon_s)[None, :]
    return 2.0 * c_max + np.max((spread * lever)[:fronts], axis=0)
