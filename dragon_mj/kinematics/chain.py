"""The chain solver: every handle on the path, one bench's handle distance
behind the handle ahead of it, at many times at once.

Handle 0 is the head's front handle; handle i+1 is the first point behind
handle i along the path whose straight-line (chord) distance from it equals
bench i's handle distance. Work is vectorized over time: the loop runs over
handles, each step solving all times together by a safeguarded Newton
iteration in the path parameter ``u``.

For batches of at most ``_WHOLE_MAX_MOMENTS`` moments the handles are found together instead, by Newton's
method on the whole chain (:func:`_whole_chain`): each step solves the chain's linearized equations by a
recurrence evaluated with cumulative products and sums, so the Python work does not grow with the handles,
and only the moments not yet settled are iterated. On the coil-in (one smooth spiral without end, walked
inward) it is used behind the head bench, and each rear handle is proved the nearest root there; on the
turn-around from the head, where the composite path's own proof of the nearest roots follows (as for
every solve on it). A handle's value then does not depend on how many handles are solved behind it (nor, on
the coil-in, on the other moments solved with it). Where a moment does not settle, the handles go one at a
time as before.

Speeds follow from the rigid-bench condition: both handles of a bench have the
same velocity component along the bench, v_i (t_i . e) = v_{i+1} (t_{i+1} . e),
with t the unit tangents and e the bench direction.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.errors import DragonError
from dragon_mj.kinematics.paths import ArchimedeanSpiral, CompositePath, Path

_MAX_ITER = 40
_MAX_EXPAND = 60
# Convergence: a Newton step below this many parameter units (radians on a
# spiral, metres on an arc) moves a handle by far less than 1e-9 m.
_U_TOL = 1e-13
# The fast path stops after a Newton step this small (parameter units): the
# error left is of order its square.
_POLISH_TOL = 1e-7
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
# Certified advancement toward the nearest root (see _advance_to_nearest): steps at most, and the step
# (relative to the arc length covered) below which it has arrived.
_ADVANCE_ITER = 400
_ADVANCE_TOL = 1e-13
# Whole-chain Newton (_whole_chain): used for at most this many moments at once (beyond, the handle-by-handle
# Newton's one step per handle and moment costs less than its two or three), with at most this many steps.
_WHOLE_MAX_MOMENTS = 48
_WHOLE_ITER = 12


class ChainError(DragonError, RuntimeError):
    """The dragon cannot be placed on the path (no handle position behind one ahead)."""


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


def _polish(path: Path, ahead_u: np.ndarray, ax: np.ndarray, ay: np.ndarray, d2: float,
            guess_u: np.ndarray, iterations: int):
    """Newton from a close guess, time by time.

    Iterates until every step is below ``_POLISH_TOL`` or ``iterations`` are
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
    return u - step, px - step * dx, py - step * dy, abs(step) <= _POLISH_TOL


def place_handles_reference(path: Path, head_u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """Handle parameters by the safe solver alone, shape (len(distances_m) + 1, T)."""
    head_u = np.atleast_1d(np.asarray(head_u, dtype=float))
    u = np.empty((len(distances_m) + 1, head_u.size))
    u[0] = head_u
    for i, d in enumerate(distances_m):
        u[i + 1] = next_handle(path, u[i], float(d))
    return u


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
        if whole and (composite or (i > 0 and _inward_spiral(path))):
            whole = False      # tried once: where it does not settle, the handles go one at a time
            rest, ok = _whole_chain(path, u[i], distances_m[i:], spiral=not composite)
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


def _inward_spiral(path: Path) -> bool:
    """Whether ``path`` is one Archimedean spiral walked inward (smooth, without end: its radius grows behind)."""
    return isinstance(path, ArchimedeanSpiral) and path.sign < 0


def _whole_chain(path: Path, front_u: np.ndarray, distances_m: np.ndarray, spiral: bool = True):
    """The handles behind ``front_u`` (shape (T,)) at the chords ``distances_m`` (m), all found together;
    ``spiral``: ``path`` is the inward spiral of :func:`_inward_spiral` (else a composite path, whose nearest
    roots its caller proves).

    The first guess puts each handle its bench's arc behind the one ahead: on
    a circle, a chord d whose tangent turns by phi spans the arc d (phi / 2) /
    sin(phi / 2), phi taken from a guess with arcs equal to chords (its turn
    capped at 2 rad: only the guess depends on it). Then Newton's
    method on the whole chain: with g_k = |P(u_(k+1)) - P(u_k)|^2 - d_k^2,
    the step solves the linearized equations g_k + dg_k/du_k e_k +
    dg_k/du_(k+1) e_(k+1) = 0 (e_0 = 0), the recurrence e_(k+1) = r_k + m_k
    e_k, as e_(k+1) = M_k sum_(j <= k) r_j / M_j with M the cumulative
    products of m (benches along the path: m > 0, M between the handles'
    parametric speed ratios). A moment's handle is settled, as in
    :func:`_polish`, once its step and every step ahead of it are below
    ``_POLISH_TOL``; settled handles no longer move (their r is 0 and m is
    1 from then on, so a handle's value depends on the handles ahead of it
    and its own moment only, whatever the chain's length or the other moments).

    Returns (u, ok): the parameters, shape (len(distances_m), T), and for each
    moment whether every handle settled, behind the one ahead and (on the
    spiral) proved the nearest root there.
    """
    d = np.asarray(distances_m, dtype=float)[:, None]
    fx, fy, fdx, fdy = (value[None] for value in path.frame_at(front_u))
    front_s = path.arclength(front_u)
    u = path.param(front_s - np.cumsum(np.broadcast_to(d, (d.size, front_u.size)), axis=0))
    _, _, dx, dy = path.frame_at(u)
    tx, ty = np.concatenate((fdx, dx)), np.concatenate((fdy, dy))
    turn = np.abs(np.arctan2(tx[:-1] * ty[1:] - ty[:-1] * tx[1:], tx[:-1] * tx[1:] + ty[:-1] * ty[1:]))
    half = 0.5 * np.minimum(turn, 2.0)          # half the turn, kappa a / 2, on a circle: chord = arc sin(half) / half
    with np.errstate(divide="ignore", invalid="ignore"):
        arc = np.where(half > 1e-8, d * half / np.sin(half), d)
    # The arcs' excess over the chords, moved along the path to first order.
    u = u + np.cumsum(d - arc, axis=0) / np.hypot(dx, dy)
    settled = np.zeros(front_u.size, dtype=int)           # per moment: the handles settled, from the front
    active = np.arange(front_u.size)                       # the moments with a handle not yet settled
    rows = np.arange(d.size)[:, None]
    for _ in range(_WHOLE_ITER):
        # Only the active moments, from one settled row above their first unsettled one (that row's r = 0
        # and m = 1 keep every sum and product as over the whole chain, to the bit).
        top = max(int(settled[active].min()) - 1, 0)
        block = u[top:, active]
        x, y, dx, dy = path.frame_at(block)
        if top == 0:
            first = fx[:, active], fy[:, active], fdx[:, active], fdy[:, active]
        else:
            first = tuple(value[None] for value in path.frame_at(u[top - 1, active]))
        ax, ay = np.concatenate((first[0], x[:-1])), np.concatenate((first[1], y[:-1]))
        adx, ady = np.concatenate((first[2], dx[:-1])), np.concatenate((first[3], dy[:-1]))
        cx, cy = x - ax, y - ay
        behind = 2.0 * (cx * dx + cy * dy)                  # dg_k / du_(k+1)
        ahead = 2.0 * (cx * adx + cy * ady)                 # -dg_k / du_k
        frozen = rows[top:] < settled[active]
        dk = d[top:]
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where(frozen, 0.0, -(cx * cx + cy * cy - dk * dk) / behind)
            m = np.where(frozen, 1.0, ahead / behind)
            gain = np.cumprod(np.concatenate((np.ones((1, active.size)), m[1:])), axis=0)
            step = gain * np.cumsum(r / gain, axis=0)
        u[top:, active] = block + step
        small = np.abs(step) <= _POLISH_TOL
        settled[active] = top + np.sum(np.logical_and.accumulate(small | frozen, axis=0), axis=0)
        active = active[settled[active] < d.size]
        if active.size == 0:
            break
    chain_u = np.concatenate((front_u[None], u))
    order = np.all(np.diff(chain_u, axis=0) < 0, axis=0)
    ok = (settled == d.size) & order
    return u, (ok & _nearest_on_spiral(path, chain_u, distances_m)) if spiral else ok


def _nearest_on_spiral(path: Path, u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """For each moment (column of the handles' parameters ``u``, shape (H, T), on the inward spiral of
    :func:`_inward_spiral`), whether every rear handle is proved the nearest root behind its front one.

    The spiral's curvature falls outward, so along a bench it is at most k, its value at the front handle; a
    curve that curved has its arc under a chord d at most 2 asin(k d / 2) / k (Schur), and over that arc (a
    total turn of at most pi) the chord from the front handle grows strictly: no nearer root. (Newton from a
    poor guess on a tight spiral can reach a root a winding further on.)
    """
    d = np.asarray(distances_m, dtype=float)[:, None]
    kappa = _spiral_curvature(path, u[:-1])
    half = 0.5 * kappa * d
    with np.errstate(invalid="ignore", divide="ignore"):
        longest = np.where(half < 1.0, 2.0 * np.arcsin(np.minimum(half, 1.0)) / kappa, -np.inf)
    s = path.arclength(u)
    return np.all(s[:-1] - s[1:] <= longest * (1.0 + 1e-9) + 1e-12, axis=0)


def _spiral_curvature(path: Path, u: np.ndarray) -> np.ndarray:
    """Curvature (1/m) of the inward spiral of :func:`_inward_spiral` at ``u``."""
    _, _, r0, r1, _, p1 = path.polar_form()
    rho, a2 = r0 + r1 * np.asarray(u, dtype=float), (r1 / p1) ** 2
    return (rho * rho + 2.0 * a2) / (rho * rho + a2) ** 1.5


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
