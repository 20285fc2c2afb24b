"""Newton's method on the whole chain at once: every handle behind a front one found together, each step by
a recurrence evaluated with cumulative products and sums (so the Python work does not grow with the
handles), only the moments not yet settled iterated; and the proof that, on the inward spiral, each rear
handle so found is the nearest root (docs/kinematics/chain.md).
"""

from __future__ import annotations

import numpy as np

from dragon_mj.kinematics.paths import Path
from dragon_mj.kinematics.spiral import ArchimedeanSpiral

# Newton (here and in the chain's fast path) stops after a step this small (parameter units): the
# error left is of order its square.
POLISH_TOL = 1e-7
# Whole-chain Newton (whole_chain): at most this many steps.
_WHOLE_ITER = 12


def inward_spiral(path: Path) -> bool:
    """Whether ``path`` is one Archimedean spiral walked inward (smooth, without end: its radius grows behind)."""
    return isinstance(path, ArchimedeanSpiral) and path.sign < 0


def whole_chain(path: Path, front_u: np.ndarray, distances_m: np.ndarray, spiral: bool = True):
    """The handles behind ``front_u`` (shape (T,)) at the chords ``distances_m`` (m), all found together;
    ``spiral``: ``path`` is the inward spiral of :func:`inward_spiral` (else a composite path, whose nearest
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
    :func:`dragon_mj.kinematics.chain._polish`, once its step and every step ahead of it are below
    ``POLISH_TOL``; settled handles no longer move (their r is 0 and m is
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
        small = np.abs(step) <= POLISH_TOL
        settled[active] = top + np.sum(np.logical_and.accumulate(small | frozen, axis=0), axis=0)
        active = active[settled[active] < d.size]
        if active.size == 0:
            break
    chain_u = np.concatenate((front_u[None], u))
    order = np.all(np.diff(chain_u, axis=0) < 0, axis=0)
    ok = (settled == d.size) & order
    return u, (ok & nearest_on_spiral(path, chain_u, distances_m)) if spiral else ok


def nearest_on_spiral(path: Path, u: np.ndarray, distances_m: np.ndarray) -> np.ndarray:
    """For each moment (column of the handles' parameters ``u``, shape (H, T), on the inward spiral of
    :func:`inward_spiral`), whether every rear handle is proved the nearest root behind its front one.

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
    """Curvature (1/m) of the inward spiral of :func:`inward_spiral` at ``u``."""
    _, _, r0, r1, _, p1 = path.polar_form()
    rho, a2 = r0 + r1 * np.asarray(u, dtype=float), (r1 / p1) ** 2
    return (rho * rho + 2.0 * a2) / (rho * rho + a2) ** 1.5
