"""Proofs that a rear handle is the nearest root behind its front handle (the chain's own definition).

A handle behind is the first point of the path behind the one ahead at the
bench's handle distance d. Two proofs, for a stretch of the path:

* :func:`stretch_certified`: if the tangent directions over the stretch span
  less than pi/2, the distance from any of its points to any point ahead of it
  grows strictly along it (each chord lies in the cone of tangents), so a root
  there is the one, simple root; on one circular arc the same holds up to a
  turning of pi (a circle's chord grows up to the diameter). Exact, from the
  path's tangent angles.
* :func:`nearest_root_proved`: for one rear handle, by sampling the distance
  along the stretch with a second-order bound between samples.
"""

from __future__ import annotations

import math

import numpy as np

from dragon_mj.kinematics.paths import CircularArc, CompositePath

# Tangent-cone test: the spread of tangent directions must stay below this (rad).
CONE_LIMIT_RAD = 0.5 * math.pi - 1e-9
# The same for a stretch on one circular arc (rad).
ARC_LIMIT_RAD = math.pi - 1e-9
# The nearest-root proof splits the path between two handles this many ways, then each stretch it
# cannot prove again, this many rounds at most.
PROOF_SPLIT = 16
PROOF_ROUNDS = 8


def stretch_certified(path: CompositePath, lo_u: np.ndarray, hi_u: np.ndarray) -> np.ndarray:
    """Whether the distance from every point of each stretch [lo_u, hi_u] to every point behind it on the
    stretch grows strictly backward (bool array): the tangent-cone test."""
    spread = path.tangent_spread(lo_u, hi_u)
    piece = path.piece_index(lo_u)
    arcs = np.array([isinstance(p, CircularArc) for p in path.pieces])
    one_arc = arcs[piece] & (piece == path.piece_index(hi_u))
    return spread < np.where(one_arc, ARC_LIMIT_RAD, CONE_LIMIT_RAD)


def nearest_root_proved(path: CompositePath, front_u: np.ndarray, rear_u: np.ndarray, distance_m: np.ndarray,
                        kappa_per_m: float) -> np.ndarray:
    """Whether each rear handle is proved the nearest, simple root behind its front handle (bool array).

    The squared distance G(sigma) = |P - front|^2 along the path (sigma = arc
    length) has G'' = 2 + 2 (P - front) . kappa N <= 2 (1 + F kappa), F an
    upper bound of the distance on the stretch. So on a stretch of length l
    between two samples, G <= (G_a + G_b) / 2 + |G_b - G_a| / 2 + (1 + F kappa) l^2 / 4;
    within sigma0 = 2 d mu / (1 + d kappa) of the rear handle G < d^2 by the
    same bound from the rear handle (mu > 0 the fold margin). Stretches not
    proved are split ``PROOF_SPLIT`` ways, ``PROOF_ROUNDS`` times at most; a
    sample at or beyond d disproves it.

    Args:
      path: the path.
      front_u, rear_u: the handles' parameters, same shape.
      distance_m: each bench's handle distance (m), broadcastable to that shape.
      kappa_per_m: the largest curvature of the path (1/m).
    """
    front_u, rear_u = np.broadcast_arrays(np.asarray(front_u, float), np.asarray(rear_u, float))
    shape = front_u.shape
    fu, ru = front_u.ravel(), rear_u.ravel()
    d = np.broadcast_to(np.asarray(distance_m, dtype=float), shape).ravel()
    fx, fy, _, _ = path.frame_at(fu)
    rx, ry, tx, ty = path.frame_at(ru)
    mu = ((fx - rx) * tx + (fy - ry) * ty) / (np.hypot(fx - rx, fy - ry) * np.hypot(tx, ty))
    sigma0 = 2.0 * d * mu / (1.0 + d * kappa_per_m)
    rear_s = path.arclength(ru)
    bad = ~(mu > 0)
    # Stretches still to prove: (case, u at both ends); the first split is even in u.
    case = np.repeat(np.flatnonzero(~bad), PROOF_SPLIT)
    w = np.arange(PROOF_SPLIT) / PROOF_SPLIT
    lo = np.tile(w, case.size // PROOF_SPLIT) if case.size else np.empty(0)
    lo_u = ru[case] + lo * (fu[case] - ru[case])
    hi_u = ru[case] + (lo + 1.0 / PROOF_SPLIT) * (fu[case] - ru[case])
    for _ in range(PROOF_ROUNDS):
        if case.size == 0:
            break
        ends = np.concatenate((lo_u, hi_u))
        x, y, _, _ = path.frame_at(ends)
        g = (x - np.tile(fx[case], 2)) ** 2 + (y - np.tile(fy[case], 2)) ** 2
        arc = path.arclength(ends)
        n = case.size
        ga, gb, sa, sb = g[:n], g[n:], arc[:n], arc[n:]
        d2 = d[case] ** 2
        # A sample (other than the rear handle itself) at or beyond d: a nearer root exists.
        beyond = ((ga >= d2) & (lo_u > ru[case])) | ((gb >= d2) & (hi_u > ru[case]))
        bad[case[beyond]] = True
        length = sb - sa
        reach = 0.5 * (np.sqrt(ga) + np.sqrt(gb) + length)
        bound = 0.5 * (ga + gb) + 0.5 * np.abs(gb - ga) + 0.25 * (1.0 + reach * kappa_per_m) * length ** 2
        proved = (bound < d2) | (sb - rear_s[case] < sigma0[case])
        keep = ~proved & ~bad[case]
        case, lo_u, hi_u = case[keep], lo_u[keep], hi_u[keep]
        if case.size:
            w = np.arange(PROOF_SPLIT) / PROOF_SPLIT
            span = (hi_u - lo_u)[:, None]
            new_lo = (lo_u[:, None] + w[None, :] * span).ravel()
            new_hi = (lo_u[:, None] + (w[None, :] + 1.0 / PROOF_SPLIT) * span).ravel()
            case, lo_u, hi_u = np.repeat(case, PROOF_SPLIT), new_lo, new_hi
    bad[case] = True  # not proved within the rounds
    return ~bad.reshape(shape)
