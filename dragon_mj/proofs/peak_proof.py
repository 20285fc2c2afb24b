"""Proof that no handle's speed ratio exceeds the peak found, anywhere in question 5's window.

The chain as a cascade. Each bench maps its front handle's arc length x (m)
to its rear handle's, and the rigid-bench relation gives the map's
derivative, the bench's *factor* F = cos(alpha) / cos(beta) (alpha, beta the
angles of the chord with the path's tangent at the front and at the rear
handle). A handle's speed ratio R_i (its speed over the head's, at any head
speed) is the product of the factors of the benches in front of it. The
variable is the head's arc length s (m); [a, b] an interval between samples.

Monotone handles. If every factor is positive, every handle moves forward,
so over [a, b] each handle stays between its positions at a and at b, and
each bench's configurations lie in the *box* X_j x X_j+1 of those ranges.
Positivity is checked on the box, which makes this sound: the bench map is
continuous (what the continuity proof of :mod:`.continuity` establishes,
which question 5 runs first), and a continuous map whose derivative is
positive wherever front and rear lie in the box cannot leave the box and
come back. A stretch whose tangent directions span less than pi/2 (one arc:
less than pi) holds every chord within pi/2 of its tangents: F > 0 there.

Three kinds of bench, for each interval:

* **Prefix** (the leading benches, each on one piece of the path over the
  whole interval, tangent spread below pi/2, or on one arc): with signed
  curvature in [k_lo, k_hi] over the stretch, psi = tangent angle - chord
  angle is, along the stretch (arc length tau from 0 to l, m), its linear
  interpolation L plus E with |E(tau)| <= (k_hi - k_lo) tau (l - tau) / l,
  so int |E| <= (k_hi - k_lo) l^2 / 6; the chord's normal component
  vanishes, 0 = int sin(psi) = int sin(L) + int (sin(L + E) - sin(L)), and
  int sin(L) = l (cos(beta) - cos(alpha)) / Theta (Theta = alpha - beta, the
  tangent's turning, at most the spread), so
  |F - 1| <= |Theta| (k_hi - k_lo) l / (6 cos(beta)), cos(beta) >= cos(spread):
  0 on an arc, about 1e-5 to 1e-3 per bench on the question-4 spirals. The
  prefix's ratios are at most prod (1 + eps), with no sample needed.
* **Suffix** (the trailing benches on the coil-in, or on one arc, tangent
  spread below pi/2): |curvature| grows toward the front, so psi is convex
  (concave, turning clockwise) and lies below (above) L; sin increases on
  the cone, so 0 <= l (cos(beta) - cos(alpha)) / Theta: F <= 1. Every handle
  behind the suffix's first one is no faster than it.
* **Middle** (the benches in the turn): ln F as a function of the bench's
  front position x (front at unit speed, rear at F) has derivative
  G = -tan(alpha) alpha' + tan(beta) beta' (1/m), with alpha' = k_f - phi',
  beta' = k_r F - phi', phi' = sin(alpha - beta) / (d cos(beta)) the chord's
  rotation (d the handle distance, k_f, k_r the curvatures at the handles), and
  G' = -alpha'^2 / cos^2(alpha) - tan(alpha) alpha'' + beta'^2 / cos^2(beta) + tan(beta) beta'' (1/m^2),
  alpha'' = k_f' - phi'', beta'' = k_r' F^2 + k_r F G - phi'',
  phi'' = (cos(alpha - beta) (alpha' - beta') cos(beta) + sin(alpha - beta) sin(beta) beta') / (d cos^2(beta)).
  Over the box, cos and sin of alpha and beta are within half their
  Lipschitz width of the mean of their values at the two ends (they move at
  most (1 + k D) / d per metre of the front and 1 / d per metre of the rear,
  D = d + both widths the longest chord in the box), which with the
  curvature bounds of :meth:`dragon_mj.kinematics.paths.CompositePath.curvature_bounds`
  bounds |G| <= Gamma and |G'| <= Gdot term by term (0 for a bench on one
  arc, where F = 1).

The middle chain is cut at its first handle K (the prefix's last): with r_j
its handles' ratios to handle K and sigma handle K's arc length (m),
y_i = ln r_i = sum_j ln F_j(x_j(sigma)) has y_i' = sum_j G_j r_j and
y_i'' = sum_j (G_j' r_j^2 + G_j r_j y_j'), so |y_i'| <= lambda_i =
sum_j Gamma_j rho_j (1/m) and |y_i''| <= M_i = sum_j (Gdot_j rho_j^2 +
Gamma_j rho_j lambda_j) (1/m^2), rho_j >= r_j. Over a sigma interval of
width h, y_i is at most its linear interpolation plus M_i x (h - x) / 2
where no handle of the chain crosses a joint of the path (there the
curvatures jump and y_i has a kink), and at most (y_i(a) + y_i(b)) / 2 +
lambda_i h / 2 anywhere. A sigma interval whose bound (plus the prefix's)
exceeds the peak is split and the chain solved at the new points (the one
root in the box, by a bracketed Newton iteration); where the prefix's own
bound is what fails, the interval is redone with the chain cut at the head
(sigma = s, the samples real, and a higher sample refined into a new peak).

Each interval between samples is bounded on its own (its end samples and
the splits inside it), so the window can be proved a block of consecutive
intervals at a time (:func:`prove_peak_blocks`, blocks sharing their end
samples), the peak carried from block to block: memory is then one block's,
however long the dragon and its window.

The bound is on the natural log of the ratio and certifies every ratio to
at most the peak times (1 + ``TOL_REL``). It is evaluated in floating
point without directed rounding: the samples' ratios carry about 1e-15 of
rounding and the handles' positions at most 1e-12 (relative), far below
``TOL_REL``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.nearest import ARC_LIMIT_RAD, CONE_LIMIT_RAD
from dragon_mj.kinematics.paths import CircularArc, CompositePath

# Every ratio is proved at most the peak times (1 + TOL_REL).
TOL_REL = 1e-9
# A sample or a refinement raises the peak only when it exceeds it by more than this share (rounding of the
# ratios, about 1e-15, must not move the answer; the proof's TOL_REL covers the difference).
RAISE_REL = 1e-12
# A failing interval is split this many ways.
SPLIT = 4
# Splitting rounds at most.
MAX_ROUNDS = 80
# A middle chain cut behind the head whose interval is narrower than this (m of the cut handle's arc
# length) and still fails is redone from the head.
MIN_CUT_WIDTH_M = 1e-6
# An interval from the head narrower than this (m) that still fails ends the proof unfinished.
MIN_WIDTH_M = 1e-12
# Newton iterations (bracketed) for a handle at a new point, and their stopping step (relative; the
# points of a spiral far from its centre carry rounding of about 1e-14 m, which a smaller step chases).
NEWTON_ITER = 60
NEWTON_TOL = 1e-12


class PeakProofError(RuntimeError):
    """The bound could not be brought below the peak (the message says where)."""


@dataclasses.dataclass(frozen=True)
class PeakProof:
    """The outcome of :func:`prove_peak`.

    Attributes:
      peak_ratio: the largest ratio found (a real sample of the chain); every ratio in the window is
        proved at most ``peak_ratio * (1 + TOL_REL)``.
      peak_head_s_m: the head's arc length there (m).
      peak_handle: its 0-based handle.
      intervals: intervals bounded (all rounds).
      rounds: splitting rounds.
      from_head: coarse intervals whose middle chain had to be redone from the head.
    """

    peak_ratio: float
    peak_head_s_m: float
    peak_handle: int
    intervals: int
    rounds: int
    from_head: int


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


def _piece_left(path: CompositePath, u: np.ndarray) -> np.ndarray:
    """Piece holding the stretch that ends at ``u`` (at a joint: the piece before it)."""
    return path.joint_u.searchsorted(u, side="left")


def _is_arc(path: CompositePath) -> np.ndarray:
    return np.array([isinstance(p, CircularArc) for p in path.pieces])


def _rho_slope(path: CompositePath) -> np.ndarray:
    """d rho / du of every piece (0 on an arc, negative where the path walks toward the centre)."""
    return np.array([p.polar_form()[3] for p in path.pieces])


def _joint_inside(path: CompositePath, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Whether a joint of the path lies strictly inside each [lo, hi]."""
    return path.joint_u.searchsorted(hi, side="left") > path.joint_u.searchsorted(lo, side="right")


# ----------------------------------------------------------------------------- the cut of each interval

@dataclasses.dataclass
class _Cut:
    """Per sample interval: the prefix end K, the suffix start J, ln of the prefix's bound, and (H, intervals)
    ln of the product of (1 + eps) in front of every handle up to K."""

    K: np.ndarray
    J: np.ndarray
    log_prefix: np.ndarray
    log_cum: np.ndarray


def _cut(path: CompositePath, u: np.ndarray, arc: np.ndarray) -> _Cut:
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
    arc_piece = ~straddle & _is_arc(path)[piece]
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
    return _Cut(K, J, np.take_along_axis(cum, K[None, :], axis=0)[0], cum)


# ----------------------------------------------------------------------------- middle chains

@dataclasses.dataclass
class _Nodes:
    """The middle chain of each column at one point: handle K at arc length ``sigma`` and the handles behind.

    Arrays are (handles, columns), handle 0 being K; columns with fewer
    benches repeat their last handle (``on`` marks the real benches).
    """

    sigma: np.ndarray
    u: np.ndarray
    arc: np.ndarray
    cos_sin: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
    log_r: np.ndarray

    def take(self, columns: np.ndarray) -> "_Nodes":
        return _Nodes(self.sigma[columns], self.u[:, columns], self.arc[:, columns],
                      tuple(c[:, columns] for c in self.cos_sin), self.log_r[:, columns])


def _nodes(path: CompositePath, u: np.ndarray, on: np.ndarray) -> _Nodes:
    """The :class:`_Nodes` of chains whose handles' parameters are ``u``; ``on`` (benches, columns) the real benches.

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
    return _Nodes(arc[0], u, arc, (ca, sa, cb, sb), log_r)


@dataclasses.dataclass
class _Batch:
    """Intervals of middle chains: the chains at both ends, the benches' handle distances (m), and per column
    ``benches`` (real benches), ``log_prefix`` (ln of the prefix's bound), ``K`` and the sample interval ``coarse``."""

    left: _Nodes
    right: _Nodes
    distance: np.ndarray
    benches: np.ndarray
    log_prefix: np.ndarray
    K: np.ndarray
    coarse: np.ndarray

    @property
    def on(self) -> np.ndarray:
        return np.arange(self.distance.shape[0])[:, None] < self.benches[None, :]

    def take(self, columns: np.ndarray) -> "_Batch":
        return _Batch(self.left.take(columns), self.right.take(columns), self.distance[:, columns],
                      self.benches[columns], self.log_prefix[columns], self.K[columns], self.coarse[columns])


def _batch(path: CompositePath, u: np.ndarray, d: np.ndarray, cut: _Cut, intervals: np.ndarray,
           head_cut: bool) -> _Batch:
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
    left = _nodes(path, u[handle, intervals[None, :]], on)
    right = _nodes(path, u[handle, intervals[None, :] + 1], on)
    log_prefix = np.zeros(intervals.size) if head_cut else cut.log_prefix[intervals]
    return _Batch(left, right, distance, benches, log_prefix, K, intervals.copy())


# ----------------------------------------------------------------------------- the bound

def _factor_bounds(ca_lo, ca_hi, sa, cb_lo, sb, d, kx, ky, rx, ry):
    """Bounds over a box of one bench's factor: (Gamma >= |G|, Gdot >= |G'|, F_hi >= F), per metre of its front.

    Args: the box's cos alpha range [ca_lo, ca_hi], |sin alpha| <= sa, cos beta >= cb_lo, |sin beta| <= sb;
    the handle distance d (m); |curvature| (1/m) and |d curvature / ds| (1/m^2) at the front (kx, rx) and
    the rear (ky, ry). Term by term from the formulas in the module docstring.
    """
    inv_b = 1.0 / cb_lo
    ta, tb = sa / ca_lo, sb * inv_b
    sdiff = np.minimum(1.0, sa + sb)              # |sin(alpha - beta)|
    f_hi = ca_hi * inv_b
    phi1 = sdiff * inv_b / d                       # |phi'|
    a1 = kx + phi1                                 # |alpha'|
    b1 = ky * f_hi + phi1                          # |beta'|
    gamma = ta * a1 + tb * b1
    phi2 = ((a1 + b1) * inv_b + sdiff * sb * b1 * inv_b ** 2) / d
    a2 = rx + phi2                                 # |alpha''|
    b2 = ry * f_hi ** 2 + ky * f_hi * gamma + phi2  # |beta''|
    gdot = (a1 / ca_lo) ** 2 + ta * a2 + (b1 * inv_b) ** 2 + tb * b2
    return gamma, gdot, f_hi


def _parabola_max(ya: np.ndarray, yb: np.ndarray, m: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Largest value over x in [0, h] of ya + (yb - ya) x / h + m x (h - x) / 2 (m >= 0, h > 0)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        x = np.clip(0.5 * h + (yb - ya) / (m * h), 0.0, h)
        value = ya + (yb - ya) * x / h + 0.5 * m * x * (h - x)
    return np.where(m * h > 0, value, np.maximum(ya, yb))


def _bench_bounds(path: CompositePath, L: _Nodes, R: _Nodes, d: np.ndarray, on: np.ndarray):
    """Per bench of middle chains between nodes ``L`` and ``R``: (Gamma, Gdot, F_hi, box), Gamma >= |G|,
    Gdot >= |G'| (per metre of the bench's front), F_hi >= F, box: the box's factor is proved positive (the
    bounds hold only there). ``d`` the handle distances (m), ``on`` the real benches."""
    w = R.arc - L.arc
    wx, wy = w[:-1], w[1:]
    kmin, kmax, rate = path.curvature_bounds(L.u, R.u)
    khat = np.maximum(np.abs(kmin), np.abs(kmax))
    kx, ky, rx, ry = khat[:-1], khat[1:], rate[:-1], rate[1:]
    piece = path.piece_index(L.u[1:])
    one_arc = (piece == _piece_left(path, R.u[:-1])) & _is_arc(path)[piece]
    reach = d + wx + wy
    pa = ((1.0 + kx * reach) * wx + wy) / d
    pb = (wx + (1.0 + ky * reach) * wy) / d
    (caL, saL, cbL, sbL), (caR, saR, cbR, sbR) = L.cos_sin, R.cos_sin
    ca_lo, ca_hi = 0.5 * (caL + caR - pa), np.minimum(1.0, 0.5 * (caL + caR + pa))
    cb_lo = 0.5 * (cbL + cbR - pb)
    sa = np.minimum(1.0, 0.5 * (np.abs(saL + saR) + pa))
    sb = np.minimum(1.0, 0.5 * (np.abs(sbL + sbR) + pb))
    flat = ~on | one_arc                           # F = 1 on one arc (and on the padding)
    box = flat | ((ca_lo > 0) & (cb_lo > 0))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        gamma, gdot, f_hi = _factor_bounds(np.where(box, ca_lo, 1.0), ca_hi, sa, np.where(box, cb_lo, 1.0), sb,
                                           d, kx, ky, rx, ry)
    return np.where(flat, 0.0, gamma), np.where(flat, 0.0, gdot), np.where(flat, 1.0, f_hi), box


def _handle_bounds(path: CompositePath, batch: _Batch) -> tuple[np.ndarray, np.ndarray]:
    """(ln of an upper bound of each middle handle's ratio to handle K over each interval, rows as the chain's
    handles; whether the bound holds there: every box's factor proved positive). Per column of ``batch``."""
    L, R, d, on = batch.left, batch.right, batch.distance, batch.on
    h = R.sigma - L.sigma
    gamma, gdot, f_hi, box = _bench_bounds(path, L, R, d, on)
    smooth = np.logical_and.accumulate(~_joint_inside(path, L.u, R.u), axis=0)
    lam, rho, m = np.zeros(h.shape), np.ones(h.shape), np.zeros(h.shape)
    out = np.zeros(L.u.shape)                       # handle K: ln r = 0
    for j in range(d.shape[0]):
        m = m + gdot[j] * rho * rho + gamma[j] * rho * lam
        lam = lam + gamma[j] * rho
        ya, yb = L.log_r[j + 1], R.log_r[j + 1]
        high = 0.5 * (ya + yb) + 0.5 * lam * h
        high = np.where(smooth[j + 1], np.minimum(high, _parabola_max(ya, yb, m, h)), high)
        with np.errstate(over="ignore", divide="ignore"):
            high = np.minimum(high, np.log(rho * f_hi[j]))
            rho = np.exp(high)
        out[j + 1] = high
    return out, np.all(box, axis=0)


def _bound(path: CompositePath, batch: _Batch) -> tuple[np.ndarray, np.ndarray]:
    """(ln of an upper bound of every ratio over each interval (inf where not proved), whether it holds)."""
    out, valid = _handle_bounds(path, batch)
    rows = np.arange(out.shape[0])[:, None] <= batch.benches[None, :]
    top = np.where(rows, out, -np.inf).max(axis=0)
    return np.where(valid, batch.log_prefix + top, np.inf), valid


def interval_bounds(path: CompositePath, distances_m: np.ndarray, samples: Samples,
                    head_cut: bool = False) -> np.ndarray:
    """ln of an upper bound of every handle's ratio over each interval between samples, shape (H, samples - 1),
    without splitting: the prefix's, the middle chain's (cut at the head with ``head_cut``), the suffix's
    (its first handle's); inf where a box's factor is not proved positive."""
    d = np.asarray(distances_m, dtype=float)
    cut = _cut(path, samples.u, path.arclength(samples.u))
    out = np.take_along_axis(cut.log_cum, np.minimum(np.arange(d.size + 1)[:, None], cut.K[None, :]), axis=0)
    middle = np.flatnonzero(cut.J > (0 if head_cut else cut.K))
    if middle.size:
        batch = _batch(path, samples.u, d, cut, middle, head_cut)
        chain_out, valid = _handle_bounds(path, batch)
        chain_out = np.where(valid, batch.log_prefix + chain_out, np.inf)
        for row in range(chain_out.shape[0]):
            handle = batch.K + row
            inside = row <= batch.benches
            out[handle[inside], middle[inside]] = chain_out[row, inside]
        last = batch.K + batch.benches
        behind = np.arange(d.size + 1)[:, None] > last[None, :]
        out[:, middle] = np.where(behind, out[last, middle][None, :], out[:, middle])
    return out


@dataclasses.dataclass(frozen=True)
class FactorBounds:
    """Bounds of one bench's factor over intervals of its front's motion (see :func:`factor_bounds`).

    Attributes:
      gamma: bound of |d ln F / dx| (1/m), x the front's arc length.
      gdot: bound of |d^2 ln F / dx^2| (1/m^2).
      f_hi: bound of F.
      proved: whether the box's factor is proved positive (the bounds hold only there).
    """

    gamma: np.ndarray
    gdot: np.ndarray
    f_hi: np.ndarray
    proved: np.ndarray


def factor_at(path: CompositePath, distance_m: float, front_s: np.ndarray) -> np.ndarray:
    """The factor F = cos(alpha) / cos(beta) of a bench of handle distance ``distance_m`` (m) whose front
    handle is at arc lengths ``front_s`` (m), its rear the nearest root behind."""
    front = path.param(np.asarray(front_s, dtype=float))
    u = np.stack((front, chain.next_handle(path, front, float(distance_m))))
    ca, _, cb, _ = bench_cosines(path, u)
    return (ca / cb)[0]


def factor_bounds(path: CompositePath, distance_m: float, front_lo_s: np.ndarray,
                  front_hi_s: np.ndarray) -> FactorBounds:
    """The middle chain's bounds of one bench's factor while its front walks each [front_lo_s, front_hi_s]
    (arc lengths, m), its rear the nearest root behind."""
    ends = []
    for s in (front_lo_s, front_hi_s):
        front = path.param(np.asarray(s, dtype=float))
        u = np.stack((front, chain.next_handle(path, front, float(distance_m))))
        ends.append(_nodes(path, u, np.ones((1, front.size), dtype=bool)))
    on = np.ones((1, ends[0].sigma.size), dtype=bool)
    gamma, gdot, f_hi, box = _bench_bounds(path, ends[0], ends[1], np.full(on.shape, float(distance_m)), on)
    return FactorBounds(gamma[0], gdot[0], f_hi[0], box[0])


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


def _split(path: CompositePath, batch: _Batch, boxed: np.ndarray) -> _Batch:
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
    mid = _nodes(path, u, on)
    mid.sigma = sigma
    # Children: (L, m1), (m1, m2), ..., (m_last, R) for every parent.
    k = SPLIT - 1
    parents = np.repeat(np.arange(batch.benches.size), SPLIT)
    pos = np.tile(np.arange(SPLIT), batch.benches.size)
    mid_index = parents * k + pos                   # the child's right end among the new points, if pos < k
    left_new, right_new = pos > 0, pos < k
    left = _stack(L.take(parents), mid.take(np.maximum(mid_index - 1, 0)), left_new)
    right = _stack(R.take(parents), mid.take(np.minimum(mid_index, mid.sigma.size - 1)), right_new)
    return _Batch(left, right, batch.distance[:, parents], batch.benches[parents], batch.log_prefix[parents],
                  batch.K[parents], batch.coarse[parents])


def _stack(old: _Nodes, new: _Nodes, use_new: np.ndarray) -> _Nodes:
    """Per column, the ``new`` nodes where ``use_new`` and the ``old`` ones elsewhere."""
    pick = lambda a, b: np.where(use_new, b, a)  # noqa: E731
    return _Nodes(pick(old.sigma, new.sigma), pick(old.u, new.u), pick(old.arc, new.arc),
                  tuple(pick(a, b) for a, b in zip(old.cos_sin, new.cos_sin)), pick(old.log_r, new.log_r))


# ----------------------------------------------------------------------------- the proof

@dataclasses.dataclass(frozen=True)
class Samples:
    """The chain at the coarse samples: head arc lengths ``s`` (m, increasing, spanning the window), every
    handle's parameter ``u`` (H, len(s)) (the chain's nearest roots) and speed ratio ``ratio`` (H, len(s))."""

    s: np.ndarray
    u: np.ndarray
    ratio: np.ndarray


def prove_peak(path: CompositePath, distances_m: np.ndarray, samples: Samples, peak: float, peak_s: float,
               peak_handle: int, refine) -> PeakProof:
    """Prove that no handle's speed ratio exceeds the peak between samples, raising the peak where it does.

    Args:
      path: the turn-around path.
      distances_m: the benches' handle distances (m).
      samples: the chain at the coarse samples.
      peak, peak_s, peak_handle: the largest ratio found so far, the head's arc length there (m), its handle.
      refine: ``refine(handles, lo, hi) -> (s, ratios)``, each handle's largest ratio on [lo, hi] (m of
        head arc length) by a local search, arrays in and out.

    Returns:
      the :class:`PeakProof` (its peak at least ``peak``).

    Raises:
      PeakProofError: when a handle walks backward or an interval cannot be proved.
    """
    backward = first_backward(samples)
    if backward is not None:
        raise backward_error(samples.s, *backward)
    return prove_peak_blocks(path, distances_m, [samples], (float(samples.s[0]), float(samples.s[-1])),
                             sample_peak(samples), peak, peak_s, peak_handle, refine)


def prove_peak_blocks(path: CompositePath, distances_m: np.ndarray, blocks, window_m: tuple[float, float],
                      best_sample: tuple[float, float, int], peak: float, peak_s: float, peak_handle: int,
                      refine) -> PeakProof:
    """:func:`prove_peak` over the samples one block of moments at a time.

    Intervals between samples are bounded independently of each other, so
    the window can be proved a block of consecutive intervals after another:
    ``blocks`` yields :class:`Samples`, each beginning with the last sample of
    the one before (no interval is left out). The peak carries from block to
    block and only rises; an interval proved under a lower peak stays proved.
    The caller has checked every handle walks forward between the samples
    (:func:`first_backward`, block by block).

    Args:
      path, distances_m, peak, peak_s, peak_handle, refine: as :func:`prove_peak`.
      blocks: the blocks of samples, in order.
      window_m: the first and last samples' head arc lengths (m), over all blocks.
      best_sample: (ratio, head arc length (m), handle) of the highest sample of all blocks, the first in
        (handle, sample) order among equals (:func:`sample_peak`; it raises the peak at once if higher).

    Returns:
      the :class:`PeakProof`: ``intervals`` and ``from_head`` summed over the blocks, ``rounds`` the most.
    """
    d = np.asarray(distances_m, dtype=float)
    state = _Peak(peak, peak_s, peak_handle, refine, window_m)
    state.see(*best_sample)
    intervals = rounds = from_head = 0
    for samples in blocks:
        proof = _Proof(path, d, samples, state)
        proof.run()
        intervals, rounds = intervals + proof.intervals, max(rounds, proof.rounds)
        from_head += len(proof.redone)
    return PeakProof(state.value, state.s, state.handle, intervals, rounds, from_head)


def sample_peak(samples: Samples) -> tuple[float, float, int]:
    """(ratio, head arc length (m), handle) of the highest sample, the first in (handle, sample) order."""
    handle, k = np.unravel_index(int(np.argmax(samples.ratio)), samples.ratio.shape)
    return float(samples.ratio[handle, k]), float(samples.s[k]), int(handle)


def first_backward(samples: Samples) -> tuple[int, int] | None:
    """(handle, sample index k) of the first handle, then the first interval [k, k + 1], in which a handle's
    parameter decreases between samples; None where every handle walks forward."""
    backward = np.diff(samples.u, axis=1) < 0
    if not np.any(backward):
        return None
    handle, k = (int(v[0]) for v in np.nonzero(backward))
    return handle, k


class WalksBackwardError(PeakProofError):
    """A handle's parameter decreases between two samples: the proof needs every handle to walk forward."""


def backward_error(s: np.ndarray, handle: int, k: int) -> WalksBackwardError:
    """The refusal for a handle that walks backward between the samples at head arc lengths ``s[k]`` and
    ``s[k + 1]`` (m)."""
    return WalksBackwardError(f"handle {handle} walks backward between head arc lengths {s[k]:.6f} and "
                              f"{s[k + 1]:.6f} m: the proof needs every handle to walk forward")


class _Proof:
    """The splitting rounds of :func:`prove_peak`."""

    def __init__(self, path: CompositePath, d: np.ndarray, samples: Samples, peak: "_Peak"):
        self.path, self.d, self.samples, self.peak = path, d, samples, peak
        self.cut = _cut(path, samples.u, path.arclength(samples.u))
        self.redone: set[int] = set()
        self.intervals, self.rounds = samples.s.size - 1, 0

    def run(self) -> PeakProof:
        cut = self.cut
        direct = cut.K == cut.J            # no middle chain: the prefix's bound is the bound
        pending = self._from_head(np.flatnonzero(direct & (cut.log_prefix > self.peak.threshold)))
        if np.any(~direct):
            pending.append(_batch(self.path, self.samples.u, self.d, cut, np.flatnonzero(~direct), head_cut=False))
        while pending:
            self.rounds += 1
            if self.rounds > MAX_ROUNDS:
                raise PeakProofError(f"the speed-ratio bound did not close in {MAX_ROUNDS} rounds")
            pending, restart = self._round(pending)
            restart -= self.redone
            if restart:
                again = np.array(sorted(restart))
                pending = [b.take(np.flatnonzero(~np.isin(b.coarse, again))) for b in pending]
                pending += self._from_head(again)
            pending = [b for b in pending if b.benches.size]
        p = self.peak
        return PeakProof(p.value, p.s, p.handle, self.intervals, self.rounds, len(self.redone))

    def _from_head(self, coarse: np.ndarray) -> list[_Batch]:
        """The middle chains of these sample intervals redone from the head (a list of one batch, or none)."""
        if coarse.size == 0:
            return []
        self.redone |= set(int(k) for k in coarse)
        return [_batch(self.path, self.samples.u, self.d, self.cut, coarse, head_cut=True)]

    def _round(self, pending: list[_Batch]) -> tuple[list[_Batch], set[int]]:
        """Bound every pending interval; split the failing ones. Returns (the children, the sample intervals
        to redo from the head)."""
        children, restart = [], set()
        for batch in pending:
            bound, valid = _bound(self.path, batch)
            self.intervals += bound.size
            fail = np.flatnonzero(bound > self.peak.threshold)
            if fail.size == 0:
                continue
            batch, valid = batch.take(fail), valid[fail]
            hopeless = self._hopeless(batch)
            restart.update(int(k) for k in batch.coarse[hopeless])
            self._check_width(batch, valid)
            keep = np.flatnonzero(~hopeless)
            if keep.size:
                split = _split(self.path, batch.take(keep), valid[keep])
                self.peak.offer(split)
                children.append(split)
        return children, restart

    def _hopeless(self, batch: _Batch) -> np.ndarray:
        """Failing intervals of chains cut behind the head that no split can prove: the prefix's bound times a
        sample already exceeds the peak, or the interval is down to ``MIN_CUT_WIDTH_M``."""
        width = batch.right.sigma - batch.left.sigma
        top = np.maximum(batch.left.log_r.max(axis=0), batch.right.log_r.max(axis=0))
        return (batch.K > 0) & ((batch.log_prefix + top > self.peak.threshold) | (width < MIN_CUT_WIDTH_M))

    @staticmethod
    def _check_width(batch: _Batch, valid: np.ndarray) -> None:
        """Raise where a failing interval from the head is down to ``MIN_WIDTH_M``."""
        stuck = np.flatnonzero((batch.K == 0) & (batch.right.sigma - batch.left.sigma < MIN_WIDTH_M))
        if stuck.size == 0:
            return
        k = stuck[0]
        where = f"near head arc length {batch.left.sigma[k]:.9f} m"
        if not valid[k]:
            raise PeakProofError(f"a bench's chord turns perpendicular to the path at one of its handles {where} "
                                 "(its rear handle stops or walks backward): the proof needs every handle to "
                                 "walk forward")
        raise PeakProofError(f"the speed-ratio bound does not close {where}")


class _Peak:
    """The peak so far; new samples from the head that exceed it are refined into a new peak.

    Args:
      value, s, handle: the peak ratio, the head's arc length there (m), its 0-based handle.
      refine: see :func:`prove_peak`.
      window_m: the first and last samples' head arc lengths (m): refinements stay inside.
    """

    REFINE_AT_MOST = 4

    def __init__(self, value: float, s: float, handle: int, refine, window_m: tuple[float, float]):
        self.value, self.s, self.handle, self.refine = value, s, handle, refine
        self.window_m = window_m

    def see(self, value: float, s: float, handle: int) -> None:
        """A real sample of the chain: it becomes the peak if it exceeds it by more than rounding."""
        if value > self.value * (1.0 + RAISE_REL):
            self.value, self.s, self.handle = value, s, handle

    @property
    def threshold(self) -> float:
        """ln of the largest ratio proved allowed: the peak times (1 + TOL_REL)."""
        return math.log(self.value) + TOL_REL

    def offer(self, batch: _Batch) -> None:
        """Look at the right ends of ``batch``'s intervals (the new points) where the chain starts at the head;
        refine the highest few that exceed the peak over their neighbours' spans."""
        real = np.flatnonzero(batch.K == 0)
        if real.size == 0:
            return
        rows = np.arange(batch.right.log_r.shape[0])[:, None]
        log_r = np.where(rows <= batch.benches[None, real], batch.right.log_r[:, real], -np.inf)
        best = log_r.max(axis=0)
        above = np.flatnonzero(best > math.log(self.value) + RAISE_REL)
        if above.size == 0:
            return
        above = above[np.argsort(-best[above])][:self.REFINE_AT_MOST]
        cols = real[above]
        handles = np.argmax(log_r[:, above], axis=0)
        lo, hi = batch.left.sigma[cols], batch.right.sigma[cols]
        lo, hi = np.maximum(lo - (hi - lo), self.window_m[0]), np.minimum(hi + (hi - lo), self.window_m[1])
        found_s, found = self.refine(handles, lo, hi)
        found_s = np.concatenate((found_s, batch.right.sigma[cols]))
        found = np.concatenate((found, np.exp(best[above])))
        handles = np.concatenate((handles, handles))
        k = int(np.argmax(found))
        if found[k] > self.value * (1.0 + RAISE_REL):
            self.value, self.s, self.handle = float(found[k]), float(found_s[k]), int(handles[k])
