"""The middle chains of the speed peak's proof (:mod:`dragon_mj.proofs.peak_proof`): the benches'
angles to the path, each sample interval's cut into prefix, middle and suffix, the middle chains at the
intervals' ends in batches, and their splitting. Derivation: ``docs/proofs/peak.md``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.nearest import ARC_LIMIT_RAD, CONE_LIMIT_RAD
from dragon_mj.kinematics.paths import CircularArc, CompositePath

# A failing interval is split this many ways.
SPLIT = 4
# Newton iterations (bracketed) for a handle at a new point, and their stopping step (relative; the
# points of a spiral far from its centre carry rounding of about 1e-14 m, which a smaller step chases).
NEWTON_ITER = 60
NEWTON_TOL = 1e-12


class PeakProofError(RuntimeError):
    """The bound could not be brought below the peak (the message says where)."""


@dataclasses.dataclass(frozen=True)
class Samples:
    """The chain at the coarse samples: head arc lengths ``s`` (m, increasing, spanning the window), every
    handle's parameter ``u`` (H, len(s)) (the chain's nearest roots) and speed ratio ``ratio`` (H, len(s))."""

    s: np.ndarray
    u: np.ndarray
    ratio: np.ndarray


# ----------------------------------------------------------------------------- geometry of benches

def bench_cosines(path: CompositePath, u: np.ndarray):
    """(cos alpha, sin alpha, cos beta, sin beta) of every bench, handles' parameters ``u`` (H, T) -> (H-1, T).

    alpha (beta) is the signed angle from the unit chord e (rear handle to
    front one) to the walking tangent at the front (rear) handle.
    """
    x, y, dx, dy = path.frame_at(u)
    ex, ey = x[:-1] - x[1:], y[:-1] - y[1:]
    norm = np.hypot(ex, ey)
    ex, ey = ex / norm, ey / norm
    speed = np.hypot(dx, dy)
    tx, ty = dx / speed, dy / speed
    return (ex * tx[:-1] + ey * ty[:-1], ex * ty[:-1] - ey * tx[:-1],
            ex * tx[1:] + ey * ty[1:], ex * ty[1:] - ey * tx[1:])


def piece_left(path: CompositePath, u: np.ndarray) -> np.ndarray:
    """Piece holding the stretch that ends at ``u`` (at a joint: the piece before it)."""
    return path.joint_u.searchsorted(u, side="left")


def is_arc(path: CompositePath) -> np.ndarray:
    return np.array([isinstance(p, CircularArc) for p in path.pieces])


def _rho_slope(path: CompositePath) -> np.ndarray:
    """d rho / du of every piece (0 on an arc, negative where the path walks toward the centre)."""
    return np.array([p.polar_form()[3] for p in path.pieces])


def joint_inside(path: CompositePath, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Whether a joint of the path lies strictly inside each [lo, hi]."""
    return path.joint_u.searchsorted(hi, side="left") > path.joint_u.searchsorted(lo, side="right")


# ----------------------------------------------------------------------------- the cut of each interval

@dataclasses.dataclass
class Cut:
    """Per sample interval: the prefix end K, the suffix start J, ln of the prefix's bound, and (H, intervals)
    ln of the product of (1 + eps) in front of every handle up to K."""

    K: np.ndarray
    J: np.ndarray
    log_prefix: np.ndarray
    log_cum: np.ndarray


def cut_chain(path: CompositePath, u: np.ndarray, arc: np.ndarray) -> Cut:
    """Prefix, middle and suffix of the chain for each interval between samples; every handle's parameter ``u``
    and arc length ``arc`` (H, samples) at the samples.

    A bench's stretch over an interval runs from its rear handle at the
    start to its front handle at the end. Inside one piece the tangent angle
    and the curvature are monotone, so their ranges come from the samples'
    values at the two ends; a stretch that touches a joint is measured
    exactly (:meth:`~dragon_mj.kinematics.paths.CompositePath.tangent_spread`,
    :meth:`~dragon_mj.kinematics.paths.CompositePath.curvature_bounds`).
    """
    lo, hi = u[1:, :-1], u[:-1, 1:]
    straddle = path.joint_u.searchsorted(hi, side="right") > path.joint_u.searchsorted(lo, side="left")
    piece = path.piece_index(lo)
    angle, kappa = path.tangent_angle(u), path.curvature(u)
    spread = np.abs(angle[:-1, 1:] - angle[1:, :-1])
    spread[straddle] = path.tangent_spread(lo[straddle], hi[straddle])
    arc_piece = ~straddle & is_arc(path)[piece]
    cone = np.where(arc_piece, spread < ARC_LIMIT_RAD, spread < CONE_LIMIT_RAD)
    prefix_ok = ~straddle & cone
    at_most_one = prefix_ok & (arc_piece | (_rho_slope(path)[piece] < 0))
    benches = lo.shape[0]
    prefix = np.where(np.all(prefix_ok, axis=0), benches, np.argmin(prefix_ok, axis=0))
    trailing = np.where(np.all(at_most_one, axis=0), benches, np.argmin(at_most_one[::-1], axis=0))
    J = benches - trailing
    K = np.minimum(prefix, J)
    # The prefix's factor bound on a spiral: |F - 1| <= |Theta| (k_hi - k_lo) l / (6 cos(spread)).
    spiral = prefix_ok & ~arc_piece & (np.arange(benches)[:, None] < K[None, :])
    length = arc[:-1, 1:][spiral] - arc[1:, :-1][spiral]
    jump = np.abs(kappa[:-1, 1:][spiral] - kappa[1:, :-1][spiral])
    eps = np.zeros(lo.shape)
    eps[spiral] = spread[spiral] * jump * length / (6.0 * np.cos(spread[spiral]))
    cum = np.concatenate((np.zeros((1, lo.shape[1])), np.cumsum(np.log1p(eps), axis=0)))
    return Cut(K, J, np.take_along_axis(cum, K[None, :], axis=0)[0], cum)


# ----------------------------------------------------------------------------- middle chains

@dataclasses.dataclass
class Nodes:
    """The middle chain of each column at one point: handle K at arc length ``sigma`` and the handles behind.

    Arrays are (handles, columns), handle 0 being K; columns with fewer
    benches repeat their last handle (``on`` marks the real benches).
    """

    sigma: np.ndarray
    u: np.ndarray
    arc: np.ndarray
    cos_sin: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
    log_r: np.ndarray

    def take(self, columns: np.ndarray) -> "Nodes":
        return Nodes(self.sigma[columns], self.u[:, columns], self.arc[:, columns],
                      tuple(c[:, columns] for c in self.cos_sin), self.log_r[:, columns])


def chain_nodes(path: CompositePath, u: np.ndarray, on: np.ndarray) -> Nodes:
    """The :class:`Nodes` of chains whose handles' parameters are ``u``; ``on`` (benches, columns) the real benches.

    Raises:
      PeakProofError: where a real bench's factor is not positive (a handle walking backward).
    """
    arc = path.arclength(u)
    with np.errstate(invalid="ignore", divide="ignore"):
        ca, sa, cb, sb = bench_cosines(path, u)
    ca, cb = np.where(on, ca, 1.0), np.where(on, cb, 1.0)
    sa, sb = np.where(on, sa, 0.0), np.where(on, sb, 0.0)
    if not np.all((ca > 0) & (cb > 0)):
        raise PeakProofError("a bench's chord is at or beyond a right angle to the path at one of its handles: "
                             "its rear handle does not move forward with its front one")
    log_r = np.concatenate((np.zeros((1, u.shape[1])), np.cumsum(np.log(ca / cb), axis=0)))
    return Nodes(arc[0], u, arc, (ca, sa, cb, sb), log_r)


@dataclasses.dataclass
class Batch:
    """Intervals of middle chains: the chains at both ends, the benches' handle distances (m), and per column
    ``benches`` (real benches), ``log_prefix`` (ln of the prefix's bound), ``K`` and the sample interval ``coarse``."""

    left: Nodes
    right: Nodes
    distance: np.ndarray
    benches: np.ndarray
    log_prefix: np.ndarray
    K: np.ndarray
    coarse: np.ndarray

    @property
    def on(self) -> np.ndarray:
        return np.arange(self.distance.shape[0])[:, None] < self.benches[None, :]

    def take(self, columns: np.ndarray) -> "Batch":
        return Batch(self.left.take(columns), self.right.take(columns), self.distance[:, columns],
                      self.benches[columns], self.log_prefix[columns], self.K[columns], self.coarse[columns])


def middle_batch(path: CompositePath, u: np.ndarray, d: np.ndarray, cut: Cut, intervals: np.ndarray,
           head_cut: bool) -> Batch:
    """Middle chains of sample ``intervals`` from the samples' handle parameters ``u`` (H, samples).

    With ``head_cut`` the chain starts at the head (K = 0, no prefix), else at the cut's K.
    """
    K = np.zeros(intervals.size, dtype=int) if head_cut else cut.K[intervals]
    J = cut.J[intervals]
    benches = J - K
    rows = int(benches.max())
    handle = np.minimum(K[None, :] + np.arange(rows + 1)[:, None], J[None, :])
    on = np.arange(rows)[:, None] < benches[None, :]
    distance = np.where(on, d[np.minimum(handle[:-1], d.size - 1)], 1.0)
    left = chain_nodes(path, u[handle, intervals[None, :]], on)
    right = chain_nodes(path, u[handle, intervals[None, :] + 1], on)
    log_prefix = np.zeros(intervals.size) if head_cut else cut.log_prefix[intervals]
    return Batch(left, right, distance, benches, log_prefix, K, intervals.copy())


# ----------------------------------------------------------------------------- splitting

def _root_between(path: CompositePath, front_u: np.ndarray, d: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                  guess: np.ndarray) -> np.ndarray:
    """The parameter in [lo, hi] at chord ``d`` (m) behind each ``front_u``: bracketed Newton iteration.

    g(y) = |P(front) - P(y)|^2 - d^2 falls through 0 on the bracket (the
    box's rear factor is positive there), so the root is the one there; a
    Newton step that leaves the bracket is replaced by bisection, and each
    column stops once its step is below ``NEWTON_TOL`` (relative).
    """
    fx, fy, _, _ = path.frame_at(front_u)
    x, d2 = guess.copy(), d * d
    todo = np.arange(x.size)
    lo, hi = lo.copy(), hi.copy()
    for _ in range(NEWTON_ITER):
        px, py, dx, dy = path.frame_at(x[todo])
        cx, cy = px - fx[todo], py - fy[todo]
        g = cx * cx + cy * cy - d2[todo]
        below = g > 0
        lo[todo] = np.where(below, x[todo], lo[todo])
        hi[todo] = np.where(below, hi[todo], x[todo])
        with np.errstate(invalid="ignore", divide="ignore"):
            new = x[todo] - g / (2.0 * (cx * dx + cy * dy))
        new = np.where((new >= lo[todo]) & (new <= hi[todo]), new, 0.5 * (lo[todo] + hi[todo]))
        moving = np.abs(new - x[todo]) > NEWTON_TOL * np.maximum(1.0, np.abs(new))
        x[todo] = new
        todo = todo[moving]
        if todo.size == 0:
            return x
    raise PeakProofError("a handle between two proved positions did not converge")


def _nearest_behind(path: CompositePath, front_u: np.ndarray, d: np.ndarray) -> np.ndarray:
    """The nearest root behind each ``front_u`` at chord ``d`` (m), by the chain's safe solver (per distance)."""
    out = np.empty_like(front_u)
    for value in np.unique(d):
        cols = d == value
        out[cols] = chain.next_handle(path, front_u[cols], float(value))
    return out


def split_batch(path: CompositePath, batch: Batch, boxed: np.ndarray) -> Batch:
    """Each interval of ``batch`` cut into ``SPLIT`` parts; the chains solved at the new points.

    Where the interval's boxes were proved (``boxed``), a handle at a new
    point is the root between its positions at the ends; elsewhere the
    nearest root behind, from the chain's own definition.
    """
    L, R = batch.left, batch.right
    w = np.arange(1, SPLIT) / SPLIT
    cols = np.repeat(np.arange(batch.benches.size), SPLIT - 1)
    frac = np.tile(w, batch.benches.size)
    sigma = L.sigma[cols] + frac * (R.sigma[cols] - L.sigma[cols])
    lo_u, hi_u = L.u[:, cols], R.u[:, cols]
    u = np.empty(lo_u.shape)
    u[0] = path.param(sigma)
    on = batch.on[:, cols]
    d = batch.distance[:, cols]
    safe = boxed[cols]
    for j in range(d.shape[0]):
        guess = lo_u[j + 1] + frac * (hi_u[j + 1] - lo_u[j + 1])
        rear = np.where(on[j], guess, u[j])
        if np.any(on[j] & safe):
            pick = on[j] & safe
            rear[pick] = _root_between(path, u[j, pick], d[j, pick], lo_u[j + 1, pick], hi_u[j + 1, pick],
                                       guess[pick])
        if np.any(on[j] & ~safe):
            pick = on[j] & ~safe
            rear[pick] = _nearest_behind(path, u[j, pick], d[j, pick])
        u[j + 1] = rear
    mid = chain_nodes(path, u, on)
    mid.sigma = sigma
    # Children: (L, m1), (m1, m2), ..., (m_last, R) for every parent.
    k = SPLIT - 1
    parents = np.repeat(np.arange(batch.benches.size), SPLIT)
    pos = np.tile(np.arange(SPLIT), batch.benches.size)
    mid_index = parents * k + pos                   # the child's right end among the new points, if pos < k
    left_new, right_new = pos > 0, pos < k
    left = _stack(L.take(parents), mid.take(np.maximum(mid_index - 1, 0)), left_new)
    right = _stack(R.take(parents), mid.take(np.minimum(mid_index, mid.sigma.size - 1)), right_new)
    return Batch(left, right, batch.distance[:, parents], batch.benches[parents], batch.log_prefix[parents],
                  batch.K[parents], batch.coarse[parents])


def _stack(old: Nodes, new: Nodes, use_new: np.ndarray) -> Nodes:
    """Per column, the ``new`` nodes where ``use_new`` and the ``old`` ones elsewhere."""
    pick = lambda a, b: np.where(use_new, b, a)  # noqa: E731
    return Nodes(pick(old.sigma, new.sigma), pick(old.u, new.u), pick(old.arc, new.arc),
                  tuple(pick(a, b) for a, b in zip(old.cos_sin, new.cos_sin)), pick(old.log_r, new.log_r))
