"""The front two benches against the rest of the dragon over a window: their closest approach, proved, from
MuJoCo.

With benches 1 .. N-1 alike (:mod:`dragon_mj.proofs.strands`), every pair of
the turn-around is, at some moment of the window, a pair whose front bench is
the head or bench 1, or a pair that module proves apart. So the turn's
clearance needs only the pairs (0, j), j >= 2, and (1, j), j >= 3.

The proof is a branch and bound over (pair, interval) items, in time:

* **Bounds.** On an interval [a, b] of length h with the pair's distance d(a),
  d(b) (or lower bounds of them), and its rate of change at most R, the
  distance stays at least (d(a) + d(b) - R h) / 2 in between.
* **Rate.** Distances are invariant under a common rigid motion, so |d'| is at
  most the largest speed of bench i's points in bench j's frame: with the
  relative twist taken at the centre O of bench i, |v_i(O) - v_j(O)| +
  |omega_i - omega_j| r_i, r_i the half diagonal of bench i (or the same with
  i and j swapped, whichever is smaller). Over an interval it is the larger of
  the two ends' bounds, widened by ``RATE_ALLOWANCE`` (as the clearance scan's).
* **Directional cones.** At a measured end t0 of an interval, with u the
  direction of MuJoCo's witness segment from board i to board j: in board
  b's frame the other board's points move by at most C_along (t - t0) along
  b's axis and C_across (t - t0) across it (C: the relative velocity's
  components there plus |omega_i - omega_j| times the moving board's half
  diagonal, the larger of the grid interval's two ends, plus
  ``RATE_ALLOWANCE`` times the whole relative velocity bound), so the moving
  board stays inside itself grown by that box, and the distance is at least
  s(u) - (C_along |u . e_along| + C_across |u . e_across|) (t - t0), s(u) the
  boards' separation along u (exact for the witness direction, a lower bound
  for any). Taken in both frames, the smaller slope; the interval's bound is
  the larger of the two ends' cones' meeting point and the whole rate's bound.
  Across neighbouring windings the relative velocity runs along the gap, so
  these slopes are about a third of the whole rate's.
* **Lower bounds first.** The boards' enclosing capsules (the axis, reaches
  included, thickened by the half width) give lower bounds of every pair at
  every moment of a grid; ``mj_geomDistance`` gives the distance where needed.
* **Branch and bound.** The smallest distance found is an upper bound U of the
  clearance; an item whose lower bound is within ``TOL_M`` of U or above is
  done; the others are evaluated exactly at their ends, then split in two.
  When none is left, no front pair comes closer than U - ``TOL_M`` anywhere
  in the window, and a local minimisation of the pair and moment that hold U
  gives that closest approach to 1e-9 m.

A negative distance (a contact) stops the search: the caller then runs the
full scan, which finds the first contact's moment.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics.benches import board_frame
from dragon_mj.proofs.bounds import board_twists
from dragon_mj.proofs.certify import Event, ScanError
from dragon_mj.proofs.clearance import CoilScan
from dragon_mj.proofs.numerics import round_up
from dragon_mj.proofs.spiral import coil_in_end_u
from dragon_mj.proofs.strands import alike_behind_head

# Grid of the first lower bounds (s, with the head at 1 m/s: metres of the head's path).
GRID_STEP_S = 0.25
# Pairs whose enclosing circles are farther apart than this (m) keep the circles' bound and the boards'
# point speeds; nearer ones get their capsules' and their relative twist's.
FAR_M = 1.5
# Pairs whose capsules come nearer than this (m) at a grid moment are measured there first.
NEAR_M = 0.35
# The clearance is proved to within this (m) before the local minimisation.
TOL_M = 1e-5
# Relative allowance for the change of the rate bound within one interval.
RATE_ALLOWANCE = 0.1
# Intervals shorter than this (s) are not split further (their bound is within R * MIN_STEP_S / 2).
MIN_STEP_S = 1e-9
# mj_geomDistance reports distances above this (m) as this: a lower bound.
DISTMAX_M = 1.0
# Moments off the grid are solved in groups by the benches their pairs need, in steps of this many.
NEED_STEP = 16
# The path's radius is sampled this often (m of arc) for the front benches' reach; the benches behind are
# looked at this many first, then twice as many, ...
RADIUS_STEP_M = 0.01
FIRST_PREFIX = 256
# An item is split into at most this many parts per round.
MAX_PARTS = 16
# Safeguards: branch-and-bound rounds and exact evaluations.
MAX_ROUNDS = 200
MAX_EVALUATIONS = 200000
# The local minimisation around the best item, this many of its lengths either side (s).
LOCAL_SPAN = 2.0


@dataclasses.dataclass(frozen=True)
class FrontClearance:
    """What :func:`front_clearance` found.

    Attributes:
      closest: the smallest distance of the front pairs over the window, its moment and pair (0-based).
      contact: whether some front pair overlaps somewhere in the window (then ``closest`` is that sample).
      evaluations: exact pair distances taken (``mj_geomDistance``).
      moments: moments at which the chain was solved and posed.
    """

    closest: Event
    contact: bool
    evaluations: int
    moments: int


def _pairs(benches: int, fronts: int) -> tuple[np.ndarray, np.ndarray]:
    """The front pairs: (f, j) for f < fronts, j >= f + 2."""
    i = np.concatenate([np.full(max(benches - f - 2, 0), f) for f in range(fronts)])
    j = np.concatenate([np.arange(f + 2, benches) for f in range(fronts)])
    return i, j


def _segment_distance(p0, p1, q0, q1) -> np.ndarray:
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


def _board_ends(front: np.ndarray, rear: np.ndarray, front_reach_m, rear_reach_m):
    """A board's tip and tail (m) from its handles (last axis x, y), its unit axis and its handle distance
    (m): the board reaches ``front_reach_m`` beyond the front handle and ``rear_reach_m`` beyond the rear one
    (broadcast against the handles' leading axes)."""
    unit, length = board_frame(front, rear)
    return front + front_reach_m * unit, rear - rear_reach_m * unit, unit, length


class _Kinematics:
    """Board axes, centres and twists of the first benches at some moments (from the chain)."""

    def __init__(self, geometry, state):
        k = state.xy_m.shape[0] - 1
        front, rear = state.xy_m[:-1], state.xy_m[1:]
        vf = state.velocity_mps[:-1]
        self.tip, self.tail, _, length = _board_ends(front, rear, geometry.front_reach_m[:k, None, None],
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
        d = _segment_distance(self.tail[i, t], self.tip[i, t], self.tail[j, t], self.tip[j, t])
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


def _cones(s_lo, r_lo, s_hi, r_hi, h) -> np.ndarray:
    """min over [0, h] of max(s_lo - r_lo t, s_hi - r_hi (h - t)): the distance's lower bound on an interval of
    length h (s) from the cones at its ends (separations s in m, slopes r in m/s; -inf or inf where an end
    has none)."""
    big = 1e30                                            # an end without a cone: its slope is as good as infinite
    r_lo, r_hi = np.minimum(r_lo, big), np.minimum(r_hi, big)
    s_lo, s_hi = np.maximum(s_lo, -big), np.maximum(s_hi, -big)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = np.clip((s_lo - s_hi + r_hi * h) / (r_lo + r_hi), 0.0, h)
    return np.where(np.isfinite(x), np.maximum(s_lo - r_lo * x, s_hi - r_hi * (h - x)), np.minimum(s_lo, s_hi))


def _separation(geometry, i: np.ndarray, j: np.ndarray, handles: np.ndarray, fromto: np.ndarray,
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
        tip, tail, axis, _ = _board_ends(front, rear, geometry.front_reach_m[bench][:, None],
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


def front_clearance(scan: CoilScan, start_s: float, end_s: float, fronts: int = 2) -> FrontClearance:
    """The smallest distance, over [start_s, end_s], between each of the first ``fronts`` benches and every
    non-neighbour bench behind it, proved to ``TOL_M`` then minimised locally.

    Only the benches :func:`benches_near_fronts` leaves are solved and paired:
    those behind stay farther than ``DISTMAX_M`` from the front benches.

    Args:
      scan: a clearance scan of the motion (its driver poses the boards; its local minimisation is used).
      start_s, end_s: the window (s).
      fronts: how many front benches.

    Raises:
      ScanError: when a safeguard count is exceeded.
    """
    motion = scan.coil
    geometry = scan.sim.geometry
    benches = benches_near_fronts(motion, start_s, end_s, fronts)
    sim = scan.sim.front(benches)       # its oracle poses only those benches
    pi, pj = _pairs(benches, fronts)
    grid = np.linspace(start_s, end_s, max(2, int(np.ceil((end_s - start_s) / GRID_STEP_S)) + 1))
    state = motion.states(grid, benches=benches)
    kin = _Kinematics(geometry, state)
    cols = np.arange(grid.size)[None, :]
    # Bounding circles and point speeds for every pair; capsules and relative twists where the circles
    # come near (the rest are far apart and barely need a bound).
    bound = kin.circle_bound(pi[:, None], pj[:, None], cols)                # (P, T)
    rate = kin.point_speed[pi[:, None], cols] + kin.point_speed[pj[:, None], cols]
    near_p, near_t = np.nonzero(bound < FAR_M)
    bound[near_p, near_t] = kin.capsule_bound(pi[near_p], pj[near_p], near_t)
    rate[near_p, near_t] = np.minimum(rate[near_p, near_t], kin.rate(pi[near_p], pj[near_p], near_t))
    grow = 1.0 + RATE_ALLOWANCE
    # The relative velocity's components along and across each board of a near pair (inf elsewhere), for
    # the directional cones.
    parts = np.full((6,) + bound.shape, np.inf)
    parts[:, near_p, near_t] = kin.rate_parts(pi[near_p], pj[near_p], near_t)
    best = [np.inf, 0.0, 0]            # value, time, pair
    counts = [0, 0]                    # evaluations, moments

    grid_poses = sim.bench_poses(state.xy_m)
    # What was measured at the grid's moments: the distance, the separation along the witness direction and
    # that direction's components along and across both boards.
    at_grid = np.full((6, pi.size, grid.size), np.nan)

    def exact(times: np.ndarray, pairs: np.ndarray) -> np.ndarray:
        """:func:`measure` of pairs[n] at times[n], shape (6, n), each pair measured once at a moment of the
        grid (an end of two items)."""
        column = np.searchsorted(grid, times).clip(0, grid.size - 1)
        column = np.where(grid[column] == times, column, -1)
        out = np.where(column >= 0, at_grid[:, pairs, column], np.nan)
        todo = np.flatnonzero(np.isnan(out[0]))
        if todo.size:
            # Each (moment, pair) once.
            _, first, back = np.unique(np.stack((times[todo], pairs[todo].astype(float))), axis=1,
                                       return_index=True, return_inverse=True)
            fresh = measure(times[todo][first], pairs[todo][first])
            out[:, todo] = fresh[:, back.ravel()]
            on = column[todo][first] >= 0
            at_grid[:, pairs[todo][first][on], column[todo][first][on]] = fresh[:, on]
        return out

    def measure(times: np.ndarray, pairs: np.ndarray) -> np.ndarray:
        """mj_geomDistance of pairs[n] at times[n] (each moment solved and posed once; the grid's are), with
        the separation of the two boards' rectangles along its witness direction u (a lower bound of the
        distance whatever u is), and u's components along and across board i, then board j: shape (6, n)
        (the last five NaN where MuJoCo gives no witness)."""
        unique, where = np.unique(times, return_inverse=True)
        on_grid = np.searchsorted(grid, unique).clip(0, grid.size - 1)
        on_grid = np.where(grid[on_grid] == unique, on_grid, -1)
        off = np.flatnonzero(on_grid < 0)
        # The moments off the grid are solved in groups that need about as many benches (each moment up to
        # its pairs' farthest bench; the groups by that count rounded up to NEED_STEP). A board beyond a
        # group's keeps an earlier pose, and is not measured then.
        need = np.zeros(unique.size, dtype=int)
        np.maximum.at(need, where, pj[pairs] + 1)
        level = np.minimum(round_up(need, NEED_STEP), benches)
        group, slot, off_poses, off_xy = np.full(unique.size, -1), np.full(unique.size, -1), [], []
        for step in np.unique(level[off]):
            members = off[level[off] == step]
            st = motion.states(unique[members], benches=int(need[members].max()))
            group[members], slot[members] = len(off_poses), np.arange(members.size)
            off_poses.append(sim.bench_poses(st.xy_m))
            off_xy.append(st.xy_m)
        order = np.argsort(where, kind="stable")
        # Plain Python lists for the loop (numpy scalars cost more to index and convert).
        moment, first, second = where[order].tolist(), pi[pairs[order]].tolist(), pj[pairs[order]].tolist()
        grid_column, off_group, off_column = on_grid.tolist(), group.tolist(), slot.tolist()
        values, witness = [], []
        fromto = sim.board_fromto
        posed = -1
        for w, i, j in zip(moment, first, second):
            if w != posed:
                posed = w
                if grid_column[w] >= 0:
                    sim.set_board_pose(grid_poses, grid_column[w])
                else:
                    sim.set_board_pose(off_poses[off_group[w]], off_column[w])
            values.append(sim.board_distance(i, j, DISTMAX_M))
            witness.append(fromto.tolist())
        out = np.empty((6, times.size))
        out[0, order] = values
        seg = np.empty((times.size, 6))
        seg[order] = witness
        # The boards' handles at each evaluation, from the grid's chain or its group's.
        i, j = pi[pairs], pj[pairs]
        handles = np.empty((4, times.size, 2))          # i's front and rear, j's front and rear
        col = on_grid[where]
        on = col >= 0
        for n, bench in enumerate((i, i + 1, j, j + 1)):
            handles[n, on] = state.xy_m[bench[on], col[on]]
        for g, xy in enumerate(off_xy):
            mine = group[where] == g
            for n, bench in enumerate((i, i + 1, j, j + 1)):
                handles[n, mine] = xy[bench[mine], slot[where][mine]]
        out[1:] = _separation(geometry, i, j, handles, seg, out[0])
        counts[0] += times.size
        counts[1] += unique.size
        below = out[0] < DISTMAX_M
        if np.any(below):
            m = int(np.flatnonzero(below)[np.argmin(out[0, below])])
            if out[0, m] < best[0]:
                best[:] = [float(out[0, m]), float(times[m]), int(pairs[m])]
        return out

    def cone_slopes(sub, q: np.ndarray) -> np.ndarray:
        """The directional cones' slopes (m/s) at ends whose witness components are ``q`` (4, n) for the items
        ``sub`` (a mask or indices): the smaller of board j's frame (i's points) and board i's (j's points)."""
        with np.errstate(invalid="ignore"):
            in_j = items["c_il"][sub] * q[2] + items["c_ia"][sub] * q[3]
            in_i = items["c_jl"][sub] * q[0] + items["c_ja"][sub] * q[1]
        return np.fmin(np.fmin(in_j, in_i), np.inf)       # NaN (no witness, or inf * 0) counts as no cone

    # A first upper bound: the exact distances of the pairs whose capsules come near (and of the nearest),
    # at the grid's moments.
    near = bound < NEAR_M
    near[np.argmin(bound, axis=0), np.arange(grid.size)] = True     # and each moment's nearest pair
    near = np.argwhere(near)
    exact(grid[near[:, 1]], near[:, 0])
    # Items: every pair on every grid interval whose bound does not clear that first upper bound already.
    p = np.repeat(np.arange(pi.size), grid.size - 1)
    k = np.tile(np.arange(grid.size - 1), pi.size)
    whole_rate = grow * np.maximum(rate[p, k], rate[p, k + 1])
    keep = 0.5 * (bound[p, k] + bound[p, k + 1] - whole_rate * (grid[k + 1] - grid[k])) < best[0] - TOL_M
    p, k, whole_rate = p[keep], k[keep], whole_rate[keep]
    ends = np.maximum(parts[:, p, k], parts[:, p, k + 1])
    slack = RATE_ALLOWANCE * ends[[2, 2, 5, 5]]         # the same allowance as the whole rate's, in m/s
    comp = ends[[0, 1, 3, 4]] + slack
    items = dict(p=p, lo=grid[k], hi=grid[k + 1], d_lo=bound[p, k], d_hi=bound[p, k + 1],
                 x_lo=np.zeros(p.size, bool), x_hi=np.zeros(p.size, bool), rate=whole_rate,
                 c_il=comp[0], c_ia=comp[1], c_jl=comp[2], c_ja=comp[3],
                 s_lo=np.full(p.size, -np.inf), s_hi=np.full(p.size, -np.inf),
                 r_lo=np.full(p.size, np.inf), r_hi=np.full(p.size, np.inf))
    for _ in range(MAX_ROUNDS):
        h = items["hi"] - items["lo"]
        lower = np.maximum(0.5 * (items["d_lo"] + items["d_hi"] - items["rate"] * h),
                           _cones(items["s_lo"], items["r_lo"], items["s_hi"], items["r_hi"], h))
        live = (lower < best[0] - TOL_M) & (h > MIN_STEP_S)
        if best[0] < 0:
            break
        if not np.any(live):
            break
        items = {key: value[live] for key, value in items.items()}
        if counts[0] > MAX_EVALUATIONS:
            raise ScanError("the front benches' clearance needed too many evaluations")
        # Ends not yet exact are evaluated first; items with exact ends are split.
        todo_lo, todo_hi = ~items["x_lo"], ~items["x_hi"]
        if np.any(todo_lo) or np.any(todo_hi):
            times = np.concatenate((items["lo"][todo_lo], items["hi"][todo_hi]))
            pairs = np.concatenate((items["p"][todo_lo], items["p"][todo_hi]))
            values = exact(times, pairs)
            n_lo = int(np.count_nonzero(todo_lo))
            lo_part, hi_part = values[:, :n_lo], values[:, n_lo:]
            items["d_lo"][todo_lo] = np.maximum(items["d_lo"][todo_lo], lo_part[0])
            items["d_hi"][todo_hi] = np.maximum(items["d_hi"][todo_hi], hi_part[0])
            items["s_lo"][todo_lo], items["r_lo"][todo_lo] = lo_part[1], cone_slopes(todo_lo, lo_part[2:])
            items["s_hi"][todo_hi], items["r_hi"][todo_hi] = hi_part[1], cone_slopes(todo_hi, hi_part[2:])
            items["x_lo"][:] = True
            items["x_hi"][:] = True
            continue
        # Split each item into as many parts as its distance above the target and its rate suggest.
        target = best[0] - TOL_M
        room = np.minimum(items["d_lo"], items["d_hi"]) - target
        h = items["hi"] - items["lo"]
        slope = np.minimum(items["rate"], np.maximum(items["r_lo"], items["r_hi"]))
        want = np.where(room > 0, np.ceil(slope * h / np.maximum(2.0 * room, 1e-300)), 2.0)
        parts_of = np.clip(want, 2, MAX_PARTS).astype(int)
        inner = parts_of - 1
        owner = np.repeat(np.arange(parts_of.size), inner)
        rank = np.arange(owner.size) - np.repeat(np.cumsum(inner) - inner, inner) + 1
        times = items["lo"][owner] + h[owner] * rank / parts_of[owner]
        values = exact(times, items["p"][owner])
        # Each item's points in order: lo, the interior ones, hi.
        first = np.cumsum(parts_of + 1) - (parts_of + 1)
        total = int(np.sum(parts_of + 1))
        t_all, d_all, s_all, r_all = np.empty(total), np.empty(total), np.empty(total), np.empty(total)
        t_all[first], d_all[first] = items["lo"], items["d_lo"]
        s_all[first], r_all[first] = items["s_lo"], items["r_lo"]
        t_all[first + parts_of], d_all[first + parts_of] = items["hi"], items["d_hi"]
        s_all[first + parts_of], r_all[first + parts_of] = items["s_hi"], items["r_hi"]
        inside = np.repeat(first, inner) + rank
        t_all[inside], d_all[inside], s_all[inside] = times, values[0], values[1]
        r_all[inside] = cone_slopes(owner, values[2:])
        item_of = np.repeat(np.arange(parts_of.size), parts_of)
        left = np.repeat(first, parts_of) + (np.arange(item_of.size) - np.repeat(np.cumsum(parts_of) - parts_of,
                                                                                 parts_of))
        items = dict(p=items["p"][item_of], lo=t_all[left], hi=t_all[left + 1], d_lo=d_all[left],
                     d_hi=d_all[left + 1], x_lo=np.ones(item_of.size, bool), x_hi=np.ones(item_of.size, bool),
                     rate=items["rate"][item_of], c_il=items["c_il"][item_of], c_ia=items["c_ia"][item_of],
                     c_jl=items["c_jl"][item_of], c_ja=items["c_ja"][item_of], s_lo=s_all[left],
                     s_hi=s_all[left + 1], r_lo=r_all[left], r_hi=r_all[left + 1])
    else:
        raise ScanError("the front benches' clearance did not converge")
    if not np.isfinite(best[0]):
        raise ScanError("no front pair came within the distance MuJoCo reports")
    value, time_s, pair = best
    closest = Event(time_s, (int(pi[pair]), int(pj[pair])), value)
    if value < 0:
        return FrontClearance(closest, True, counts[0], counts[1])
    span = LOCAL_SPAN * GRID_STEP_S
    refined = scan.local_min(np.array([closest.benches]), max(start_s, time_s - span), min(end_s, time_s + span),
                             tol_s=1e-9)
    if refined.distance_m < closest.distance_m:
        closest = refined
    return FrontClearance(closest, False, counts[0], counts[1])
