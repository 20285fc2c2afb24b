"""The front pairs' bounds for :mod:`dragon_mj.proofs.probe`: the boards' axes, centres and twists, their
circles', capsules' and directional cones' lower bounds, the witness separation, and how many benches can
come near the front ones. Derivation: ``docs/proofs/front-benches.md``.
"""

from __future__ import annotations

import numpy as np

from dragon_mj.kinematics.benches import board_frame
from dragon_mj.proofs.bounds import board_twists
from dragon_mj.proofs.spiral import coil_in_end_u
from dragon_mj.proofs.strands import alike_behind_head

# mj_geomDistance reports distances above this (m) as this: a lower bound.
DISTMAX_M = 1.0
# The path's radius is sampled this often (m of arc) for the front benches' reach; the benches behind are
# looked at this many first, then twice as many, ...
RADIUS_STEP_M = 0.01
FIRST_PREFIX = 256


def front_pairs(benches: int, fronts: int) -> tuple[np.ndarray, np.ndarray]:
    """The front pairs: (f, j) for f < fronts, j >= f + 2."""
    i = np.concatenate([np.full(max(benches - f - 2, 0), f) for f in range(fronts)])
    j = np.concatenate([np.arange(f + 2, benches) for f in range(fronts)])
    return i, j


def segment_distance(p0, p1, q0, q1) -> np.ndarray:
    """Distance between segments p0-p1 and q0-q1 (arrays of 2-D points, last axis), 0 where they cross."""
    def point_segment(x, a, b):
        ab = b - a
        t = np.clip(np.sum((x - a) * ab, axis=-1) / np.maximum(np.sum(ab * ab, axis=-1), 1e-300), 0.0, 1.0)
        return np.hypot(*np.moveaxis(a + t[..., None] * ab - x, -1, 0))

    def cross(o, a, b):
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])

    d = np.minimum(np.minimum(point_segment(p0, q0, q1), point_segment(p1, q0, q1)),
                   np.minimum(point_segment(q0, p0, p1), point_segment(q1, p0, p1)))
    crossing = ((cross(p0, p1, q0) * cross(p0, p1, q1) < 0) & (cross(q0, q1, p0) * cross(q0, q1, p1) < 0))
    return np.where(crossing, 0.0, d)


def board_ends(front: np.ndarray, rear: np.ndarray, front_reach_m, rear_reach_m):
    """A board's tip and tail (m) from its handles (last axis x, y), its unit axis and its handle distance
    (m): the board reaches ``front_reach_m`` beyond the front handle and ``rear_reach_m`` beyond the rear one
    (broadcast against the handles' leading axes)."""
    unit, length = board_frame(front, rear)
    return front + front_reach_m * unit, rear - rear_reach_m * unit, unit, length


class FrontKinematics:
    """Board axes, centres and twists of the first benches at some moments (from the chain)."""

    def __init__(self, geometry, state):
        k = state.xy_m.shape[0] - 1
        front, rear = state.xy_m[:-1], state.xy_m[1:]
        vf = state.velocity_mps[:-1]
        self.tip, self.tail, _, length = board_ends(front, rear, geometry.front_reach_m[:k, None, None],
                                                     geometry.rear_reach_m[:k, None, None])
        self.centre = 0.5 * (self.tip + self.tail)
        self.front, self.front_velocity = front, vf
        self.omega, self.point_speed = board_twists(geometry, state.xy_m, state.velocity_mps)
        half_length = 0.5 * (length + geometry.front_reach_m[:k, None] + geometry.rear_reach_m[:k, None])
        self.half_diagonal = np.hypot(half_length, geometry.half_width_m[:k, None])
        self.half_width = np.broadcast_to(geometry.half_width_m[:k, None], length.shape)

    def velocity_at(self, k, t, x):
        """Velocity (m/s) of bench k's rigid motion at point x, at moment t."""
        rel = x - self.front[k, t]
        w = self.omega[k, t][..., None]
        return self.front_velocity[k, t] + w * np.stack((-rel[..., 1], rel[..., 0]), axis=-1)

    def circle_bound(self, i, j, t) -> np.ndarray:
        """Lower bound (m) of the distance of boards i and j at moment t (their enclosing circles')."""
        gap = self.centre[i, t] - self.centre[j, t]
        return np.hypot(gap[..., 0], gap[..., 1]) - self.half_diagonal[i, t] - self.half_diagonal[j, t]

    def capsule_bound(self, i, j, t) -> np.ndarray:
        """Lower bound (m) of the distance of boards i and j at moment t (their capsules')."""
        d = segment_distance(self.tail[i, t], self.tip[i, t], self.tail[j, t], self.tip[j, t])
        return d - self.half_width[i, t] - self.half_width[j, t]

    def rate_parts(self, i, j, t) -> np.ndarray:
        """Per frame board b and moving board a, (a, b) = (i, j) then (j, i): bounds (m/s) on the components,
        along b's axis and across it, of the velocity of a's points in b's frame, and on its size:
        |e . V| + |omega_a - omega_b| r_a, V the relative velocity at a's centre, r_a its half diagonal.
        Shape (6, ...): (i in j) along, across, whole; (j in i) along, across, whole."""
        dw = np.abs(self.omega[i, t] - self.omega[j, t])
        out = []
        for a, b in ((i, j), (j, i)):
            o = self.centre[a, t]
            dv = self.velocity_at(a, t, o) - self.velocity_at(b, t, o)
            axis = self.tip[b, t] - self.tail[b, t]
            axis = axis / np.hypot(axis[..., 0], axis[..., 1])[..., None]
            spin = dw * self.half_diagonal[a, t]
            along = axis[..., 0] * dv[..., 0] + axis[..., 1] * dv[..., 1]
            across = axis[..., 0] * dv[..., 1] - axis[..., 1] * dv[..., 0]
            out += [np.abs(along) + spin, np.abs(across) + spin, np.hypot(dv[..., 0], dv[..., 1]) + spin]
        return np.stack(out)

    def rate(self, i, j, t) -> np.ndarray:
        """Bound (m/s) on the rate of change of the distance of boards i and j at moment t."""
        dw = np.abs(self.omega[i, t] - self.omega[j, t])
        out = []
        for a, b in ((i, j), (j, i)):
            o = self.centre[a, t]
            dv = self.velocity_at(a, t, o) - self.velocity_at(b, t, o)
            out.append(np.hypot(dv[..., 0], dv[..., 1]) + dw * self.half_diagonal[a, t])
        return np.minimum(out[0], out[1])


def benches_near_fronts(motion, start_s: float, end_s: float, fronts: int = 2, within_m: float = DISTMAX_M) -> int:
    """How many benches, from the head, can come within ``within_m`` (m) of the first ``fronts`` over
    [start_s, end_s] (s); all of them where that is not shown.

    The front benches' handles walk the path between where handle ``fronts`` is at the start and where the head
    is at the end, so they stay within the path's largest radius there (sampled every ``RADIUS_STEP_M``,
    plus half of it: the radius changes at most as fast as the arc length), and their boards within that plus
    the distance from a handle to its board's farthest corner (a point between the handles is no farther out
    than the farther handle). A board whose handles are both on the coil-in spiral at radius rho or more at the end was
    farther out before (the radius grows backward along that spiral); its points are at least
    min(sqrt(rho^2 - (d/2)^2), rho - reach) - half width from the centre (a chord between two points at rho or
    more comes no nearer than that). From the first board such that it and every one behind it are that far
    beyond the front benches' radius plus ``within_m``, none need be paired.
    """
    g, path = motion.geometry, motion.path
    fr, rr, hw, d = g.front_reach_m, g.rear_reach_m, g.half_width_m, g.handle_distance_m
    first = motion.states(np.array([start_s]), benches=fronts)
    head_arc = float(motion.head_s(np.array(end_s)))
    arcs = np.append(np.arange(float(path.arclength(first.u[fronts])[0]), head_arc, RADIUS_STEP_M), head_arc)
    handle_rho = float(np.max(np.hypot(*path.point(arcs).T))) + 0.5 * RADIUS_STEP_M
    k = slice(0, fronts)
    front_rho = handle_rho + float(np.max(np.hypot(np.maximum(fr[k], rr[k]), hw[k])))
    # With the benches behind the head alike, a far board has only far boards behind it (their handles are
    # farther out, and the floor grows with rho): the chain is solved a growing prefix at a time.
    k = min(g.benches, FIRST_PREFIX) if alike_behind_head(g) else g.benches
    while True:
        last = motion.states(np.array([end_s]), benches=k)
        rho = np.hypot(last.xy_m[:-1, 0, 0], last.xy_m[:-1, 0, 1])          # each board's front handle
        floor = (np.minimum(np.sqrt(np.maximum(rho ** 2 - (0.5 * d[:k]) ** 2, 0.0)), rho - np.maximum(fr, rr)[:k])
                 - hw[:k])
        far = (last.u[:-1, 0] <= coil_in_end_u(path)) & (floor >= front_rho + within_m)
        far[:fronts + 1] = False
        behind = np.logical_and.accumulate(far[::-1])[::-1]
        if behind.any():
            return int(np.argmax(behind))
        if k >= g.benches:
            return g.benches
        k = min(2 * k, g.benches)


def cones_bound(s_lo, r_lo, s_hi, r_hi, h) -> np.ndarray:
    """min over [0, h] of max(s_lo - r_lo t, s_hi - r_hi (h - t)): the distance's lower bound on an interval of
    length h (s) from the cones at its ends (separations s in m, slopes r in m/s; -inf or inf where an end
    has none)."""
    big = 1e30                                            # an end without a cone: its slope is as good as infinite
    r_lo, r_hi = np.minimum(r_lo, big), np.minimum(r_hi, big)
    s_lo, s_hi = np.maximum(s_lo, -big), np.maximum(s_hi, -big)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = np.clip((s_lo - s_hi + r_hi * h) / (r_lo + r_hi), 0.0, h)
    return np.where(np.isfinite(x), np.maximum(s_lo - r_lo * x, s_hi - r_hi * (h - x)), np.minimum(s_lo, s_hi))


def witness_separation(geometry, i: np.ndarray, j: np.ndarray, handles: np.ndarray, fromto: np.ndarray,
                distance_m: np.ndarray) -> np.ndarray:
    """For boards i and j with handles (4, n, 2: i's front and rear, j's front and rear; m) and MuJoCo's
    witness segments ``fromto`` (n, 6, from board i to board j): the separation (m) of the two rectangles
    along u, the segment's direction (min over j's corners of u . x minus max over i's of u . x, less 1e-9 m:
    a lower bound of their distance for any unit u), and |u . e| along and across board i, then board j.
    Shape (5, n); NaN (separation -inf) where the distance is not below ``DISTMAX_M`` or not positive."""
    u = fromto[:, 3:5] - fromto[:, 0:2]
    norm = np.hypot(u[:, 0], u[:, 1])
    valid = (distance_m > 0) & (distance_m < DISTMAX_M) & (norm > 1e-12)
    u = u / np.where(valid, norm, 1.0)[:, None]
    out = np.full((5, len(norm)), np.nan)
    out[0] = -np.inf
    extent = []
    for n, (bench, front, rear) in enumerate(((i, handles[0], handles[1]), (j, handles[2], handles[3]))):
        tip, tail, axis, _ = board_ends(front, rear, geometry.front_reach_m[bench][:, None],
                                         geometry.rear_reach_m[bench][:, None])
        across = np.stack((-axis[:, 1], axis[:, 0]), axis=1)
        hw = geometry.half_width_m[bench]
        centre_u = np.sum(0.5 * (tip + tail) * u, axis=1)
        half_u = (0.5 * np.abs(np.sum((tip - tail) * u, axis=1)) + hw * np.abs(np.sum(across * u, axis=1)))
        extent.append((centre_u - half_u, centre_u + half_u))
        out[1 + 2 * n] = np.where(valid, np.abs(np.sum(axis * u, axis=1)), np.nan)
        out[2 + 2 * n] = np.where(valid, np.abs(np.sum(across * u, axis=1)), np.nan)
    out[0] = np.where(valid, extent[1][0] - extent[0][1] - 1e-9, -np.inf)
    return out

