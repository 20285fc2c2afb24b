"""The chain's safe solver: each handle behind the one ahead by a bracket grown backward, then Newton steps
guarded by bisection, all times at once; on a composite path each root proved the nearest, else the nearest
found by certified advancement. The fast paths of :mod:`.chain` fall back on it (docs/kinematics/chain.md).
"""

from __future__ import annotations

import numpy as np

from dragon_mj.errors import DragonError
from dragon_mj.kinematics.paths import Path

_MAX_ITER = 40
_MAX_EXPAND = 60
# Convergence: a Newton step below this many parameter units (radians on a
# spiral, metres on an arc) moves a handle by far less than 1e-9 m.
_U_TOL = 1e-13
# Certified advancement toward the nearest root (see _advance_to_nearest): steps at most, and the step
# (relative to the arc length covered) below which it has arrived.
_ADVANCE_ITER = 400
_ADVANCE_TOL = 1e-13


class ChainError(DragonError, RuntimeError):
    """The dragon cannot be placed on the path (no handle position behind one ahead)."""


def _residual(path: Path, u: np.ndarray, ax: np.ndarray, ay: np.ndarray, d2: float):
    """g = |P(u) - ahead|^2 - d^2 and dg/du."""
    x, y, dx, dy = path.frame_at(u)
    cx, cy = x - ax, y - ay
    return cx * cx + cy * cy - d2, 2.0 * (cx * dx + cy * dy)


def _converged(step: np.ndarray, scale: float) -> bool:
    """Whether every Newton step is below the tolerance, relative to the parameter scale."""
    return bool(np.max(np.abs(step)) <= _U_TOL * scale)


def _scale(u: np.ndarray) -> float:
    return max(1.0, float(np.max(np.abs(u))))


def next_handle(path: Path, ahead_u: np.ndarray, distance_m: float) -> np.ndarray:
    """Parameter of the handle one chord ``distance_m`` behind each ``ahead_u``.

    The plain, safe solver: a bracket [lo, hi] is grown backward from the
    handle ahead (where the chord is 0), a quarter bench at a time and then
    wider, until the chord exceeds the distance; Newton steps that leave the
    bracket are replaced by bisection. The probes can step over a stretch of
    the path that comes back within the distance (a pair of roots, as before
    a fold): on a composite path every root is then proved the nearest
    (:func:`dragon_mj.kinematics.nearest.stretch_certified`, else
    :func:`dragon_mj.kinematics.nearest.nearest_root_proved`), and where it is not,
    the nearest root is found by certified advancement from the handle ahead
    (:func:`_advance_to_nearest`).

    Args:
      path: the path.
      ahead_u: parameter of the handle ahead, shape (T,).
      distance_m: the bench's handle distance (m).

    Raises:
      ChainError: when no point behind is that far away, or Newton fails.
    """
    d2 = distance_m * distance_m
    ax, ay, vx, vy = path.frame_at(ahead_u)
    step = 0.25 * distance_m / np.hypot(vx, vy)
    hi = ahead_u.copy()
    lo = np.full_like(ahead_u, -np.inf)
    probe = ahead_u.copy()
    for _ in range(_MAX_EXPAND):
        open_ = ~np.isfinite(lo)
        if not np.any(open_):
            break
        probe = np.where(open_, probe - step, probe)
        g, _ = _residual(path, probe, ax, ay, d2)
        lo = np.where(open_ & (g > 0), probe, lo)
        hi = np.where(open_ & (g <= 0), probe, hi)
        step = step * 1.5
    else:
        raise ChainError(f"no handle position {distance_m:.6g} m behind the one ahead on this path")
    x = 0.5 * (lo + hi)
    for _ in range(_MAX_ITER):
        g, dg = _residual(path, x, ax, ay, d2)
        lo = np.where(g > 0, x, lo)
        hi = np.where(g <= 0, x, hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = x - g / dg
        inside = (newton >= lo) & (newton <= hi)
        new = np.where(inside, newton, 0.5 * (lo + hi))
        if _converged(new - x, _scale(x)):
            return _nearest_checked(path, ahead_u, new, distance_m)
        x = new
    raise ChainError(f"the handle {distance_m:.6g} m behind did not converge on this path")


def _nearest_checked(path: Path, ahead_u: np.ndarray, rear_u: np.ndarray, distance_m: float) -> np.ndarray:
    """``rear_u``, except where a composite path's root is not proved the nearest: there the nearest root."""
    if not hasattr(path, "max_curvature_per_m"):
        return rear_u
    from dragon_mj.kinematics.nearest import nearest_root_proved, stretch_certified

    kappa = path.max_curvature_per_m()
    bad = ~stretch_certified(path, rear_u, ahead_u)
    if np.any(bad):
        bad[bad] = ~nearest_root_proved(path, ahead_u[bad], rear_u[bad], distance_m, kappa)
    if np.any(bad):
        rear_u = rear_u.copy()
        rear_u[bad] = _advance_to_nearest(path, ahead_u[bad], distance_m, kappa)
    return rear_u


def _advance_to_nearest(path, ahead_u: np.ndarray, distance_m: float, kappa_per_m: float) -> np.ndarray:
    """The nearest point behind each ``ahead_u`` at chord ``distance_m`` (m), walking back from it in certified
    steps.

    With tau the arc length behind the handle ahead and G(tau) the squared
    distance to it, G'' = 2 (1 + kappa (P - ahead) . n) <= 2 A, A = 1 + kappa (D + 2 d),
    for every step shorter than 2 d from a point at distance D. So from a
    point with G < d^2 and slope G', G stays below d^2 over the step
    (-G' + sqrt(G'^2 + 4 A (d^2 - G))) / (2 A): the walk never passes a root
    and ends at the nearest one. Near a simple root the steps shrink like
    Newton's; a stretch that only comes near the distance (a fold's root
    pair that has vanished) is crossed in steps of about sqrt((d^2 - G) / A).
    """
    d, d2 = float(distance_m), float(distance_m) ** 2
    ax, ay, _, _ = path.frame_at(ahead_u)
    start = path.arclength(ahead_u)
    tau = np.zeros(ahead_u.shape)
    u = ahead_u.copy()
    todo = np.arange(u.size)
    for _ in range(_ADVANCE_ITER):
        x, y, dx, dy = path.frame_at(u[todo])
        cx, cy = x - ax[todo], y - ay[todo]
        g = cx * cx + cy * cy
        slope = -2.0 * (cx * dx + cy * dy) / np.hypot(dx, dy)      # dG / dtau
        a = 1.0 + kappa_per_m * (np.sqrt(g) + 2.0 * d)
        gap = np.maximum(d2 - g, 0.0)
        step = np.minimum(2.0 * gap / (slope + np.sqrt(slope * slope + 4.0 * a * gap)), 2.0 * d)
        step = np.where(gap > 0, step, 0.0)
        tau[todo] += step
        u[todo] = path.param(start[todo] - tau[todo])
        todo = todo[step > _ADVANCE_TOL * np.maximum(1.0, tau[todo])]
        if todo.size == 0:
            return u
    raise ChainError(f"the nearest handle position {distance_m:.6g} m behind was not reached on this path")


def place_handles_reference(path: Path, head_u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """Handle parameters by the safe solver alone, shape (len(distances_m) + 1, T)."""
    head_u = np.atleast_1d(np.asarray(head_u, dtype=float))
    u = np.empty((len(distances_m) + 1, head_u.size))
    u[0] = head_u
    for i, d in enumerate(distances_m):
        u[i + 1] = next_handle(path, u[i], float(d))
    return u
