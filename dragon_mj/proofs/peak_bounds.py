"""The speed peak's bounds (:mod:`dragon_mj.proofs.peak_proof`): one bench's factor and its derivatives over
a box, every middle handle's ratio over an interval, and the bounds of every ratio between samples without
splitting. Derivation: ``docs/proofs/peak.md``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.paths import CompositePath
from dragon_mj.proofs.peak_chains import (Batch, Nodes, Samples, bench_cosines, chain_nodes, cut_chain, is_arc,
                                          joint_inside, middle_batch, piece_left)


def _factor_bounds(ca_lo, ca_hi, sa, cb_lo, sb, d, kx, ky, rx, ry):
    """Bounds over a box of one bench's factor: (Gamma >= |G|, Gdot >= |G'|, F_hi >= F), per metre of its front.

    Args: the box's cos alpha range [ca_lo, ca_hi], |sin alpha| <= sa, cos beta >= cb_lo, |sin beta| <= sb;
    the handle distance d (m); |curvature| (1/m) and |d curvature / ds| (1/m^2) at the front (kx, rx) and
    the rear (ky, ry). Term by term from the formulas of ``docs/proofs/peak.md``.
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


def _bench_bounds(path: CompositePath, L: Nodes, R: Nodes, d: np.ndarray, on: np.ndarray):
    """Per bench of middle chains between nodes ``L`` and ``R``: (Gamma, Gdot, F_hi, box), Gamma >= |G|,
    Gdot >= |G'| (per metre of the bench's front), F_hi >= F, box: the box's factor is proved positive (the
    bounds hold only there). ``d`` the handle distances (m), ``on`` the real benches."""
    w = R.arc - L.arc
    wx, wy = w[:-1], w[1:]
    kmin, kmax, rate = path.curvature_bounds(L.u, R.u)
    khat = np.maximum(np.abs(kmin), np.abs(kmax))
    kx, ky, rx, ry = khat[:-1], khat[1:], rate[:-1], rate[1:]
    piece = path.piece_index(L.u[1:])
    one_arc = (piece == piece_left(path, R.u[:-1])) & is_arc(path)[piece]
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


def _handle_bounds(path: CompositePath, batch: Batch) -> tuple[np.ndarray, np.ndarray]:
    """(ln of an upper bound of each middle handle's ratio to handle K over each interval, rows as the chain's
    handles; whether the bound holds there: every box's factor proved positive). Per column of ``batch``."""
    L, R, d, on = batch.left, batch.right, batch.distance, batch.on
    h = R.sigma - L.sigma
    gamma, gdot, f_hi, box = _bench_bounds(path, L, R, d, on)
    smooth = np.logical_and.accumulate(~joint_inside(path, L.u, R.u), axis=0)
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


def batch_bound(path: CompositePath, batch: Batch) -> tuple[np.ndarray, np.ndarray]:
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
    cut = cut_chain(path, samples.u, path.arclength(samples.u))
    out = np.take_along_axis(cut.log_cum, np.minimum(np.arange(d.size + 1)[:, None], cut.K[None, :]), axis=0)
    middle = np.flatnonzero(cut.J > (0 if head_cut else cut.K))
    if middle.size:
        batch = middle_batch(path, samples.u, d, cut, middle, head_cut)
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
        ends.append(chain_nodes(path, u, np.ones((1, front.size), dtype=bool)))
    on = np.ones((1, ends[0].sigma.size), dtype=bool)
    gamma, gdot, f_hi, box = _bench_bounds(path, ends[0], ends[1], np.full(on.shape, float(distance_m)), on)
    return FactorBounds(gamma[0], gdot[0], f_hi[0], box[0])
