"""The turn-around's strands, certified clear without MuJoCo: the proof that lets the clearance scan stop early.

Why the scan may stop. When benches 1 .. N-1 are alike (same handle distance,
reaches and width: the body and the tail of the problem), the handle behind
each of them is the same function of the handle ahead, so the configuration
of benches i .. j (i >= 1) is fixed by where handle i is. Bench pair (i, j)
at time t is then bench pair (1, j - i + 1) at the moment tau when handle 1
was where handle i is now. Scanning the whole dragon over [start, t*]
therefore covers, at every later time, every pair whose front bench i >= 1
has its front handle between where handle 1 was at ``start`` and at t*.
What is left after t* are the pairs with a front bench *outer* (its front
handle past handle 1's position at t*, on the coil-out spiral a winding
beyond the turn: the head is always outer) or *inner* (its front handle
behind handle 1's position at ``start``, on the coil-in spiral, as are all
benches behind it). This module proves those stay at least ``delta`` apart,
with the spiral coordinates of :mod:`dragon_mj.search.spiral`, interval by
interval over [t*, end], in four parts:

1. pairs of benches both on the coil-in spiral: every board's eta range lies
   in one band narrower than the pitch (so different windings are apart),
   and along the strand the boards follow each other in Theta (bench i and
   i + 2 by their relative motion, farther ones by their swept ranges);
2. the same for pairs on the coil-out spiral;
3. outer boards against coil-in boards: their eta bands are apart modulo the
   pitch (the two spirals interleave half a pitch apart);
4. outer boards against the boards on the turn: their radial ranges are apart.

Any part that fails returns the reason, and the caller scans on with MuJoCo.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .spiral import RATE_ALLOWANCE, RHO_FLOOR_M, SpiralBoxes, spiral_boxes

# Interval between the certificate's moments (s, with the head at 1 m/s: metres of the head's path).
STEP_S = 1.0
# Along a strand, benches up to this many places apart beyond a neighbour are compared by their relative
# motion; farther ones by their swept ranges.
RELATIVE_REACH = 4


@dataclasses.dataclass(frozen=True)
class StrandProof:
    """The outcome of :func:`certify_strands`.

    Attributes:
      proved: whether every part held on every interval.
      reason: why not (empty when proved).
      intervals: how many intervals were checked.
    """

    proved: bool
    reason: str
    intervals: int


def alike_behind_head(geometry) -> bool:
    """Whether benches 1 .. N-1 are alike, so the early stop of the clearance scan applies."""
    rows = (geometry.handle_distance_m, geometry.front_reach_m, geometry.rear_reach_m, geometry.half_width_m)
    return geometry.benches >= 3 and all(np.all(r[1:] == r[1]) for r in rows)


@dataclasses.dataclass(frozen=True)
class _Swept:
    """Ranges over one interval: each board's swept ranges and its rates (max of both ends, widened)."""

    theta: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]   # lo_a, hi_a, lo_b, hi_b (b's winding as a's)
    theta_lo: np.ndarray
    theta_hi: np.ndarray
    eta_lo: np.ndarray
    eta_hi: np.ndarray
    rho_lo: np.ndarray
    rho_hi: np.ndarray
    rho_floor: np.ndarray
    omega: np.ndarray          # (K, 2): at both ends
    centre_speed: np.ndarray
    point_speed: np.ndarray


def _sweep(boxes: SpiralBoxes, k: int, h: float, pitch_m: float) -> _Swept:
    """The boards' ranges swept over interval k (between moments k and k+1), h its length (s).

    A coordinate with rate at most R stays within its ends' range widened by (R h - |change|) / 2.
    """
    b = pitch_m / (2.0 * np.pi)
    grow = 1.0 + RATE_ALLOWANCE
    omega = grow * np.maximum(np.abs(boxes.omega[:, k]), np.abs(boxes.omega[:, k + 1]))
    c = grow * np.maximum(boxes.centre_speed[:, k], boxes.centre_speed[:, k + 1])
    v = grow * np.maximum(boxes.point_speed[:, k], boxes.point_speed[:, k + 1])
    rho_rate = np.minimum(c, v)
    rho_floor = np.maximum(np.minimum(boxes.rho_lo[:, k], boxes.rho_lo[:, k + 1]) - 0.5 * rho_rate * h, 1e-9)
    g = np.sqrt(1.0 + (b / rho_floor) ** 2)
    theta_rate = np.minimum(omega + c / rho_floor, v / rho_floor)
    eta_rate = np.minimum(b * omega + g * c, g * v)
    centre_a = 0.5 * (boxes.theta_lo[:, k] + boxes.theta_hi[:, k])
    centre_b = 0.5 * (boxes.theta_lo[:, k + 1] + boxes.theta_hi[:, k + 1])
    turns = np.round((centre_a - centre_b) / (2.0 * np.pi))

    def swept(lo, hi, rate, shift):
        lo_a, hi_a, lo_b, hi_b = lo[:, k], hi[:, k], lo[:, k + 1] + shift, hi[:, k + 1] + shift
        reach = rate * h
        return (np.minimum(lo_a, lo_b) - np.maximum(0.0, 0.5 * (reach - np.abs(lo_b - lo_a))),
                np.maximum(hi_a, hi_b) + np.maximum(0.0, 0.5 * (reach - np.abs(hi_b - hi_a))))

    theta = swept(boxes.theta_lo, boxes.theta_hi, theta_rate, 2.0 * np.pi * turns)
    eta = swept(boxes.eta_lo, boxes.eta_hi, eta_rate, -pitch_m * turns)
    rho = swept(boxes.rho_lo, boxes.rho_hi, rho_rate, 0.0)
    ends = (boxes.theta_lo[:, k], boxes.theta_hi[:, k], boxes.theta_lo[:, k + 1] + 2.0 * np.pi * turns,
            boxes.theta_hi[:, k + 1] + 2.0 * np.pi * turns)
    both = np.stack((boxes.omega[:, k], boxes.omega[:, k + 1]), axis=-1)
    return _Swept(ends, theta[0], theta[1], eta[0], eta[1], rho[0], rho[1], rho_floor, both, c, v)


def _strand_clear(sw: _Swept, members: np.ndarray, outward: bool, h: float, delta_m: float, pitch_m: float) -> str:
    """Parts 1 and 2: every non-neighbour pair among ``members`` (consecutive benches on one spiral) stays
    ``delta_m`` apart over the interval; '' or why not.

    Args:
      outward: Theta falls along the chain (the coil-out spiral) instead of rising (the coil-in one).
    """
    if members.size < 3:
        return ""
    b = pitch_m / (2.0 * np.pi)
    floor = sw.rho_floor[members]
    if np.min(floor) - delta_m < RHO_FLOOR_M:
        return "a strand board comes near the centre"
    rho0 = np.min(floor) - delta_m
    g = np.sqrt(1.0 + (b / rho0) ** 2)
    # Different windings: one eta band narrower than the pitch by g delta.
    if (np.min(sw.eta_lo[members]) + pitch_m) - np.max(sw.eta_hi[members]) < g * delta_m:
        return "a strand's eta band is too wide"
    # Along the strand (Theta rising along the chain; mirrored on the coil-out spiral):
    # gap(i, j) = Theta_lo(j) - Theta_hi(i) for j > i.
    if outward:
        lo_a, hi_a, lo_b, hi_b = (-sw.theta[1][members], -sw.theta[0][members],
                                  -sw.theta[3][members], -sw.theta[2][members])
        lo_sw, hi_sw = -sw.theta_hi[members], -sw.theta_lo[members]
    else:
        lo_a, hi_a, lo_b, hi_b = (x[members] for x in sw.theta)
        lo_sw, hi_sw = sw.theta_lo[members], sw.theta_hi[members]
    need = delta_m / rho0
    # Benches i and i+n, n = 2 .. RELATIVE_REACH + 1, by their relative motion: the gap's rate is at most
    # |omega_i - omega_j| + |c_i| / rho_i + |c_j| / rho_j (or their point speeds over rho).
    om = sw.omega[members]
    grow = 1.0 + RATE_ALLOWANCE
    c_over = sw.centre_speed[members] / floor
    v_over = sw.point_speed[members] / floor
    for n in range(2, min(RELATIVE_REACH + 2, members.size)):
        d_omega = grow * np.max(np.abs(om[:-n] - om[n:]), axis=-1)
        rate = np.minimum(d_omega + c_over[:-n] + c_over[n:], v_over[:-n] + v_over[n:])
        gap_a = lo_a[n:] - hi_a[:-n]
        gap_b = lo_b[n:] - hi_b[:-n]
        if np.any(0.5 * (gap_a + gap_b - rate * h) < need):
            return "two benches of a strand come near each other"
    # Benches farther apart along the strand, by their swept ranges.
    far = RELATIVE_REACH + 2
    if members.size > far:
        later_min = np.minimum.accumulate(lo_sw[::-1])[::-1]
        if np.any(later_min[far:] - hi_sw[:-far] < need):
            return "two benches of a strand come near each other"
    return ""


def _outer_clear(sw: _Swept, outer: np.ndarray, in_strand: np.ndarray, delta_m: float, pitch_m: float) -> str:
    """Part 3: every outer board stays ``delta_m`` from every coil-in board over the interval; '' or why not.

    Only the coil-in boards whose radial range comes within ``delta_m`` of an
    outer board's are candidates (along the strand the radial ranges grow, so
    prefix maxima and suffix minima bound them); each candidate pair must be
    apart in eta or in Theta for every winding difference m.
    """
    b = pitch_m / (2.0 * np.pi)
    rho_lo, rho_hi = sw.rho_lo[in_strand], sw.rho_hi[in_strand]
    reach_out = np.maximum.accumulate(rho_hi)                  # nondecreasing along the strand
    reach_in = np.minimum.accumulate(rho_lo[::-1])[::-1]       # nondecreasing along the strand
    first = np.searchsorted(reach_out, sw.rho_lo[outer] - delta_m, side="left")
    last = np.searchsorted(reach_in, sw.rho_hi[outer] + delta_m, side="right")
    count = np.maximum(last - first, 0)
    if not count.sum():
        return ""
    i = np.repeat(outer, count)
    j = in_strand[np.concatenate([np.arange(f, f + c) for f, c in zip(first, count)])]
    apart = np.maximum(sw.rho_lo[j] - sw.rho_hi[i], sw.rho_lo[i] - sw.rho_hi[j]) >= delta_m
    rho0 = np.minimum(sw.rho_floor[i], sw.rho_floor[j]) - delta_m
    if np.any(~apart & (rho0 < RHO_FLOOR_M)):
        return "an outer board comes near the centre"
    rho0 = np.maximum(rho0, RHO_FLOOR_M)
    g = np.sqrt(1.0 + (b / rho0) ** 2)
    centre = 0.5 * ((sw.eta_lo[j] + sw.eta_hi[j]) - (sw.eta_lo[i] + sw.eta_hi[i]))
    m0 = np.round(centre / pitch_m)
    for shift in (-1.0, 0.0, 1.0):
        m = m0 + shift
        eta_gap = np.maximum(sw.eta_lo[j] - m * pitch_m - sw.eta_hi[i], sw.eta_lo[i] - (sw.eta_hi[j] - m * pitch_m))
        theta_gap = np.maximum(sw.theta_lo[j] + 2.0 * np.pi * m - sw.theta_hi[i],
                               sw.theta_lo[i] - (sw.theta_hi[j] + 2.0 * np.pi * m))
        apart_m = (eta_gap >= g * delta_m) | (theta_gap >= delta_m / rho0)
        if np.any(~apart & ~apart_m):
            return "an outer board comes near the coil-in spiral"
    if np.any(~apart & (sw.eta_hi[i] - sw.eta_lo[i] + sw.eta_hi[j] - sw.eta_lo[j] >= pitch_m)):
        return "an outer board's eta range is too wide"
    return ""


def certify_strands(geometry, motion, times_s: np.ndarray, delta_m: float, outer_from_m: float,
                    inner_behind_m: float, outer_after_s: float) -> StrandProof:
    """Prove that, over [times_s[0], times_s[-1]], every non-neighbour pair whose front bench is inner
    (front handle behind ``inner_behind_m`` of path) and, from ``outer_after_s`` on, every one whose front
    bench is outer (front handle at or past ``outer_from_m``) stays at least ``delta_m`` apart.

    Args:
      geometry: the dragon's geometry.
      motion: the turn-around motion (a :class:`dragon_mj.turn.TurnMotion`, head at 1 m/s).
      times_s: the certificate's moments (s), increasing.
      delta_m: the distance to keep (m), positive.
      outer_from_m, inner_behind_m: path arc lengths (m) of the outer and inner limits.
      outer_after_s: when the outer pairs start to count (s), one of ``times_s``.
    """
    pitch = float(motion.turn.pitch_m)
    path = motion.path
    state = motion.states(times_s)
    boxes = spiral_boxes(geometry, state.xy_m, state.velocity_mps, pitch)
    s = path.arclength(state.u)                         # (H, T) handles' path arc lengths
    entry_u, exit_u = float(path.joint_u[0]), float(path.joint_u[-1])
    b = pitch / (2.0 * np.pi)
    count = len(times_s) - 1
    for k in range(count):
        h = float(times_s[k + 1] - times_s[k])
        sw = _sweep(boxes, k, h, pitch)
        front_u, rear_u = state.u[:-1], state.u[1:]
        out_strand = np.flatnonzero(rear_u[:, k] >= exit_u)        # both handles on the coil-out spiral from a on
        in_strand = np.flatnonzero(front_u[:, k + 1] <= entry_u)   # both on the coil-in spiral until b
        late = times_s[k] >= outer_after_s
        outer = np.flatnonzero(s[:-1, k + 1] >= outer_from_m) if late else np.zeros(0, dtype=int)
        inner = np.flatnonzero(s[:-1, k] < inner_behind_m)
        where = f"at {times_s[k]:.3f} .. {times_s[k + 1]:.3f} s"
        if not (np.isin(outer, out_strand).all() and np.isin(inner, in_strand).all()):
            return StrandProof(False, f"an outer or inner bench is not on its spiral {where}", k)
        for members, outward in ((in_strand, False), (out_strand, True))[:2 if late else 1]:
            why = _strand_clear(sw, members, outward, h, delta_m, pitch)
            if why:
                return StrandProof(False, f"{why} {where}", k)
        if outer.size == 0:
            continue
        rho0 = float(np.min(sw.rho_floor[outer])) - delta_m
        g = np.sqrt(1.0 + (b / max(rho0, 1e-9)) ** 2)
        if in_strand.size:
            why = _outer_clear(sw, outer, in_strand, delta_m, pitch)
            if why:
                return StrandProof(False, f"{why} {where}", k)
        on_turn = np.setdiff1d(np.arange(geometry.benches), np.union1d(out_strand, in_strand))
        if on_turn.size and np.min(sw.rho_lo[outer]) - np.max(sw.rho_hi[on_turn]) < delta_m:
            return StrandProof(False, f"outer benches come near the benches on the turn {where}", k)
    return StrandProof(True, "", count)
