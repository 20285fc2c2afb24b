"""The chain solver: every handle on the path, one bench's handle distance behind the handle ahead of it
(the chord), at many times at once; and the handles' speeds by the rigid-bench condition.

:func:`place_handles` extrapolates each handle's parameter from the ones ahead and polishes it by Newton
steps, or solves the whole chain at once (:mod:`.chain_whole`), verifies the result and falls back on the
safe solver (:mod:`.chain_safe`) where it does not settle; :func:`solve` adds the speeds. The method, and
why a handle's value does not depend on how many are solved behind it: docs/kinematics/chain.md.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics.chain_safe import ChainError, next_handle, place_handles_reference
from dragon_mj.kinematics.chain_whole import POLISH_TOL, inward_spiral, whole_chain
from dragon_mj.kinematics.paths import CompositePath, Path

__all__ = ["ChainError", "ChainState", "chord_errors", "nearest_behind", "next_handle", "place_handles",
           "place_handles_reference", "solve", "speed_ratios"]

# Largest array (elements) evaluated at once when checking the whole chain.
_BLOCK_ELEMENTS = 8192
# Newton steps the fast path tries before handing a time to the safe solver.
_FAST_ITER = 8
# Polynomial extrapolation of the next handle's parameter from the k+1 before
# it (newest first), k gaps of equal benches: the k-th finite difference of
# the gaps taken as zero.
_EXTRAPOLATE = {2: (3.0, -3.0, 1.0), 3: (4.0, -6.0, 4.0, -1.0), 4: (5.0, -10.0, 10.0, -5.0, 1.0),
                5: (6.0, -15.0, 20.0, -15.0, 6.0, -1.0), 6: (7.0, -21.0, 35.0, -35.0, 21.0, -7.0, 1.0)}
_EXTRAPOLATE_OLDEST_FIRST = {k: np.array(c[::-1]) for k, c in _EXTRAPOLATE.items()}
# Largest accepted error of a chord (m) before falling back to the safe solver.
_CHORD_TOL = 1e-10
# Whole-chain Newton (whole_chain): used for at most this many moments at once (beyond, the handle-by-handle
# Newton's one step per handle and moment costs less than its two or three).
_WHOLE_MAX_MOMENTS = 48


@dataclasses.dataclass(frozen=True)
class ChainState:
    """Every handle at every requested time.

    Attributes:
      times_s: the times (s), shape (T,).
      u: path parameter of each handle, shape (H, T); row 0 is the head's front handle.
      xy_m: handle centres (m), shape (H, T, 2).
      speed_mps: handle speeds (m/s), shape (H, T).
      velocity_mps: handle velocity vectors (m/s), shape (H, T, 2) (along the path's tangent; a handle
        walking backward has it against the walking direction).
    """

    times_s: np.ndarray
    u: np.ndarray
    xy_m: np.ndarray
    speed_mps: np.ndarray
    velocity_mps: np.ndarray | None = None


def _polish(path: Path, ahead_u: np.ndarray, ax: np.ndarray, ay: np.ndarray, d2: float,
            guess_u: np.ndarray, iterations: int):
    """Newton from a close guess, time by time.

    Iterates until every step is below ``POLISH_TOL`` or ``iterations`` are
    spent; after the first step, only the times not yet settled are iterated
    (near a joint of a composite path a few times need more steps than the
    rest). Returns (u, x, y, ok): the parameters, the points moved by the
    last step to first order, and for each time whether its last step was
    below the tolerance and it lies behind ``ahead_u``.
    """
    u, x, y, small = _newton_step(path, guess_u, ax, ay, d2)
    if not small.all():
        todo = np.flatnonzero(~small)
        su, sax, say = u[todo], ax[todo], ay[todo]
        for _ in range(iterations - 1):
            su, sx, sy, ssmall = _newton_step(path, su, sax, say, d2)
            if ssmall.all():
                break
        u[todo], x[todo], y[todo], small[todo] = su, sx, sy, ssmall
    return u, x, y, small & (u < ahead_u)


def _newton_step(path: Path, u: np.ndarray, ax: np.ndarray, ay: np.ndarray, d2: float):
    """One Newton step on |P(u) - ahead|^2 = d^2: (new u, point moved to first order, |step| small)."""
    px, py, dx, dy = path.frame_at(u)
    cx, cy = px - ax, py - ay
    with np.errstate(divide="ignore", invalid="ignore"):
        step = (cx * cx + cy * cy - d2) / (2.0 * (cx * dx + cy * dy))
    return u - step, px - step * dx, py - step * dy, abs(step) <= POLISH_TOL


def place_handles(path: Path, head_u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """Parameters of all handles, shape (len(distances_m) + 1, T), row 0 = ``head_u``.

    Fast path: inside a run of benches of one handle distance, the next
    bench's parameter gap is extrapolated from the gaps before it (they vary
    smoothly along the chain) and polished by Newton steps; the first benches
    of a run start from the gap before it, scaled by the distances, and the
    head bench from one handle distance of arc behind the head. The times at
    which that does not converge (a bench straddling a joint of a composite
    path, say) are solved by the safe :func:`next_handle`, the others kept. The
    result is verified as a whole (:func:`chord_errors`, :func:`nearest_behind`);
    if it fails, the chain is solved again by :func:`place_handles_reference`.
    """
    return _place_with_frame(path, head_u, distances_m)[0]


def _place_with_frame(path: Path, head_u: np.ndarray, distances_m: np.ndarray):
    """:func:`place_handles`, also returning the verified handles' ``path.frame_at(u)`` (x, y, dx, dy)."""
    head_u = np.atleast_1d(np.asarray(head_u, dtype=float))
    distances_m = np.asarray(distances_m, dtype=float)
    u = np.empty((len(distances_m) + 1, head_u.size))
    u[0] = head_u
    ax, ay, dx, dy = path.frame_at(head_u)
    run = 0  # benches before this one, in the current run of equal distances
    whole = head_u.size <= _WHOLE_MAX_MOMENTS
    composite = isinstance(path, CompositePath)
    for i, d in enumerate(distances_m):
        # The turn-around from the head (its roots are proved the nearest below), the coil-in behind the head bench.
        if whole and (composite or (i > 0 and inward_spiral(path))):
            whole = False      # tried once: where it does not settle, the handles go one at a time
            rest, ok = whole_chain(path, u[i], distances_m[i:], spiral=not composite)
            if ok.all():
                u[i + 1:] = rest
                break
        run = run + 1 if i > 0 and distances_m[i - 1] == d else 0
        if run >= 2:
            coeffs = _EXTRAPOLATE_OLDEST_FIRST[min(run, max(_EXTRAPOLATE))]
            guess = coeffs @ u[i + 1 - len(coeffs):i + 1]
        elif run == 1:
            guess = 2.0 * u[i] - u[i - 1]
        elif i > 0:
            guess = u[i] - (u[i - 1] - u[i]) * (d / distances_m[i - 1])
        else:
            # One chord's worth of arc behind: never past the root, as a chord is never longer than its arc.
            guess = u[0] - d / np.hypot(dx, dy)
        u[i + 1], ax, ay, ok = _polish(path, u[i], ax, ay, d * d, guess, _FAST_ITER)
        if not ok.all():
            # Only the times where Newton did not settle go to the safe solver.
            bad = ~ok
            u[i + 1, bad] = next_handle(path, u[i, bad], float(d))
            ax[bad], ay[bad], _, _ = path.frame_at(u[i + 1, bad])
    frame = _frame_in_blocks(path, u)
    if not _verified(path, u, frame[0], frame[1], distances_m):
        u = place_handles_reference(path, head_u, distances_m)
        frame = _frame_in_blocks(path, u)
    elif hasattr(path, "tangent_spread"):
        # On a composite path (the turn-around) a bench on a tight arc can have another root nearer than
        # the one the fast path converged to: where the nearest root is not proved, solve safely.
        bad = ~_nearest_proved(path, u, distances_m)
        if np.any(bad):
            u[:, bad] = place_handles_reference(path, head_u[bad], distances_m)
            frame = _frame_in_blocks(path, u)
    return u, frame


def _nearest_proved(path, u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """For each time (column), whether every rear handle is proved the nearest root behind its front one."""
    from dragon_mj.kinematics.nearest import nearest_root_proved, stretch_certified

    ok = stretch_certified(path, u[1:], u[:-1])
    rows, cols = np.nonzero(~ok)
    if rows.size:
        ok[rows, cols] = nearest_root_proved(path, u[rows, cols], u[rows + 1, cols], distances_m[rows],
                                             path.max_curvature_per_m())
    return np.all(ok, axis=0)


def _row_blocks(rows: int, columns: int):
    """Slices of at most ``_BLOCK_ELEMENTS`` elements' worth of rows, covering ``rows``."""
    step = max(1, _BLOCK_ELEMENTS // max(columns, 1))
    return [slice(r, min(r + step, rows)) for r in range(0, rows, step)]


def _frame_in_blocks(path: Path, u: np.ndarray):
    """``path.frame_at(u)`` for a (handles, T) array, evaluated a block of rows at a time.

    Same values; keeps the temporaries small (large fresh arrays cost page faults).
    """
    out = tuple(np.empty(u.shape) for _ in range(4))
    for rows in _row_blocks(u.shape[0], u[0].size):
        for target, value in zip(out, path.frame_at(u[rows])):
            target[rows] = value
    return out


def _verified(path: Path, u: np.ndarray, x: np.ndarray, y: np.ndarray, distances_m: np.ndarray) -> bool:
    """Whether every chord is within ``_CHORD_TOL`` and every rear handle the nearest behind (one sample)."""
    d = np.asarray(distances_m, dtype=float)
    for rows in _row_blocks(u.shape[0] - 1, u[0].size):
        pair = slice(rows.start, rows.stop + 1)  # the benches' front handles and the one behind the last
        if chord_errors(x[pair], y[pair], d[rows]).max() > _CHORD_TOL:
            return False
        if not _nearest_behind(path, u[pair], x[rows], y[rows], d[rows], 1).all():
            return False
    return True


def chord_errors(x: np.ndarray, y: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """|distance between neighbouring handles - the bench's handle distance| (m), shape (benches, T)."""
    return np.abs(np.hypot(x[:-1] - x[1:], y[:-1] - y[1:]) - np.asarray(distances_m, dtype=float)[:, None])


def nearest_behind(path: Path, u: np.ndarray, distances_m: np.ndarray, samples: int = 1) -> np.ndarray:
    """For each bench and time, whether the path between its handles stays within a chord of the front one.

    Samples ``samples`` evenly spaced parameters strictly between the two
    handles: each must be closer than the handle distance to the front handle,
    so the rear handle is the nearest point behind at that distance (up to the
    sampling). Shape (benches, T).
    """
    fx, fy, _, _ = path.frame_at(u[:-1])
    return _nearest_behind(path, u, fx, fy, distances_m, samples)


def _nearest_behind(path: Path, u: np.ndarray, fx: np.ndarray, fy: np.ndarray, distances_m: np.ndarray,
                    samples: int) -> np.ndarray:
    """:func:`nearest_behind` given the front handles' points ``fx``, ``fy`` (m), shape (benches, T)."""
    ok = np.ones(u[:-1].shape, dtype=bool)
    d2 = (np.asarray(distances_m, dtype=float) ** 2)[:, None]
    for k in range(1, samples + 1):
        w = k / (samples + 1)
        x, y, _, _ = path.frame_at((1 - w) * u[:-1] + w * u[1:])
        ok &= (x - fx) ** 2 + (y - fy) ** 2 < d2
    return ok


def speed_ratios(x: np.ndarray, y: np.ndarray, dx: np.ndarray, dy: np.ndarray, signed: bool = False) -> np.ndarray:
    """Each handle's speed over the head's, from positions and dP/du of all handles (rows).

    Rigid bench i: v_i (t_i . e_i) = v_{i+1} (t_{i+1} . e_i), e_i the bench
    direction, t the unit tangents. With ``signed`` the ratio of the
    handles' velocities along the path (negative: walking backward).
    """
    out = np.empty(np.shape(x))
    out[0] = 1.0
    for rows in _row_blocks(out.shape[0] - 1, out[0].size):  # small temporaries: see _frame_in_blocks
        pair, behind = slice(rows.start, rows.stop + 1), slice(rows.start + 1, rows.stop + 1)
        norm = np.hypot(dx[pair], dy[pair])
        tx, ty = dx[pair] / norm, dy[pair] / norm
        ex, ey = x[rows] - x[behind], y[rows] - y[behind]
        out[behind] = (tx[:-1] * ex + ty[:-1] * ey) / (tx[1:] * ex + ty[1:] * ey)
    np.cumprod(out, axis=0, out=out)
    return out if signed else np.abs(out, out=out)


def solve(path: Path, head_s_m: np.ndarray, distances_m: np.ndarray, head_speed_mps: float,
          times_s: np.ndarray | None = None) -> ChainState:
    """Place every handle and its speed at each head arc length ``head_s_m`` (m)."""
    head_s_m = np.atleast_1d(np.asarray(head_s_m, dtype=float))
    u, (x, y, dx, dy) = _place_with_frame(path, path.param(head_s_m), np.asarray(distances_m, dtype=float))
    along = head_speed_mps * speed_ratios(x, y, dx, dy, signed=True)   # velocity along the path (m/s)
    scale = along / np.hypot(dx, dy)
    times = head_s_m / head_speed_mps if times_s is None else np.asarray(times_s, dtype=float)
    return ChainState(times, u, np.stack((x, y), axis=-1), np.abs(along),
                      np.stack((dx * scale, dy * scale), axis=-1))
