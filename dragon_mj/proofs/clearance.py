"""A certified scan of the benches' signed clearance along a motion (the coil-in, the turn-around).

The clearance c(t) is the smallest signed distance between two non-neighbour benches at time t (m;
negative = overlap), read from MuJoCo. :class:`CoilScan` proves, interval by interval, that no contact can
hide between two samples (rate bounds, conservative advancement, whole samples, then the failing pairs
alone), or finds the first contact; where the whole samples go and each interval's verdict are in
:mod:`dragon_mj.proofs.clearance_steps`. With a margin M it scans c(t) - M (a contact: closer than M; the
rate bounds stand). Derivation: ``docs/proofs/clearance-scan.md``.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.driver.sim import DragonSim
from dragon_mj.proofs.bounds import rate_bound
from dragon_mj.proofs.certify import Dip, Event, PairTask, ScanError, ScanResult, WholeSample, until_overlap
from dragon_mj.proofs.clearance_steps import MAX_STEP_S, RATE_ALLOWANCE, interval_verdict, plan_whole_samples
from dragon_mj.proofs.numerics import brent_root

# A sample's rate bound covers intervals at least this long (s) on either side.
MIN_RATE_HORIZON_S = 0.05
# Whole samples: PILOT_SAMPLES evenly spaced over the range first (listing the pairs within two half
# widths), then samples between them (clearance_steps.plan_whole_samples).
PILOT_SAMPLES = 16
# Whole samples take mj_geomDistance for the pairs whose capsules are closer than this
# share of the detection distance; the others keep their capsules' distance (a lower bound).
EXACT_SHARE = 0.6
# A sample's detection distance D covers its neighbouring intervals when 2 D
# exceeds the rate bound times the step: D >= this share of rate * step
# (half of it, and 10 % more).
DETECTION_SHARE = 0.55
# Roots: located to ROOT_TOL_S (Brent's method); the
# left side of the first root is covered up to COVER_TOL_S before it, with
# at most MAX_COVER samples.
ROOT_TOL_S = 1e-10
COVER_TOL_S = 1e-9
MAX_COVER = 20000
# Local minimisation (following a close approach): points per zoom round, resolution (s).
ZOOM_POINTS = 13
ZOOM_TOL_S = 1e-6
# A grazing minimum's moment: the vertex of the parabola through the distances this far (s) either side of
# the zoom's best moment (there the distance rises far above its rounding; at the zoom's 1e-6 s it does not).
VERTEX_HALF_S = 1e-4
# With the head's front handle nearer the centre than this share of the head's handle distance, the chain
# solver's fast path gives way to its slow, safe one for a whole call.
NEAR_CENTRE_SHARE = 0.5
# Whole samples are computed this many moments at a time (memory).
WHOLE_BLOCK = 512
# Distances above this (m) are reported as this by mj_geomDistance (a lower bound).
PAIR_DISTMAX_M = 1.0


class CoilScan:
    """Scans the clearance of one motion of the dragon (a coil-in, or the turn-around), from MuJoCo.

    Args:
      sim: the MuJoCo driver of the dragon (its boards' gaps are changed).
      coil: the motion: a :class:`dragon_mj.kinematics.coil.CoilIn` or anything with its ``path``, ``head_s(times)``
        and ``states(times, benches=k)`` (such as :class:`dragon_mj.kinematics.turn.TurnMotion`).
      fronts: scan only the pairs whose front bench is among the first ``fronts`` (0-based i < fronts), for a
        caller that proves the others (:func:`dragon_mj.proofs.coil_front.coil_scan`); all pairs when None.
      margin_m: a contact is two benches closer than this (m): the scan certifies c(t) - margin_m. The
        samples, dips and pair tasks hold distances less the margin; what the scan returns (events, traces,
        local minima) holds the distances themselves.
    """

    def __init__(self, sim: DragonSim, coil, fronts: int | None = None, margin_m: float = 0.0):
        self.sim = sim
        self.coil = coil
        self.fronts = fronts
        self.margin_m = float(margin_m)
        self.geometry = sim.geometry
        self.whole_samples = 0
        self.pair_samples = 0
        self._closest: Event | None = None
        self._dips: tuple[Dip, ...] = ()
        self._trace: list[tuple[float, float]] = []

    # -- evaluations ----------------------------------------------------------------

    def _chain(self, times: np.ndarray, benches: int | None = None) -> chain.ChainState:
        """Chain state at ``times`` for the first ``benches`` benches (all by default)."""
        return self.coil.states(np.atleast_1d(np.asarray(times, dtype=float)), benches=benches)

    def whole(self, times: np.ndarray, step_s: np.ndarray | float, detection_m: np.ndarray | float,
              stop_on_overlap: bool = False) -> list[WholeSample]:
        """Samples of the whole dragon at ``times`` (sorted).

        Each sample's detection distance is at least ``detection_m`` and large
        enough that the pairs beyond it are covered over intervals of
        ``step_s`` (per sample or one for all). With ``stop_on_overlap`` the
        samples end at the first one that shows an overlap, and the moments
        with the head near the spiral centre (where the chain solver's fast
        path gives way to its slow, safe one for a whole call) are solved
        separately, only if nothing overlaps before them.
        """
        times = np.atleast_1d(np.asarray(times, dtype=float))
        step_s = np.broadcast_to(np.asarray(step_s, dtype=float), times.shape)
        detection_m = np.broadcast_to(np.asarray(detection_m, dtype=float), times.shape)
        if stop_on_overlap and times.size > 1 and isinstance(self.coil, CoilIn):
            radius = self.coil.path.b * np.abs(self.coil.path.param(self.coil.head_s(times)))
            split = int(np.searchsorted(-radius, -NEAR_CENTRE_SHARE * float(self.geometry.handle_distance_m[0])))
            if 0 < split < times.size:
                out = self.whole(times[:split], step_s[:split], detection_m[:split], True)
                if out[-1].value < 0:
                    return out
                return out + self.whole(times[split:], step_s[split:], detection_m[split:], True)
        out = []
        # In blocks of WHOLE_BLOCK moments (each with its neighbours, whose rate bounds widen its own):
        # the same samples as all at once, in a fraction of the memory.
        for first in range(0, times.size, WHOLE_BLOCK):
            last = min(first + WHOLE_BLOCK, times.size)
            lo, hi = max(0, first - 1), min(times.size, last + 1)
            part = self._whole_block(times[lo:hi], step_s[lo:hi], detection_m[lo:hi], first - lo, last - lo,
                                     stop_on_overlap)
            out += part
            if stop_on_overlap and part and part[-1].value < 0:
                break
        self.whole_samples += len(out)
        return out

    def _whole_block(self, times: np.ndarray, step_s: np.ndarray, detection_m: np.ndarray, first: int, last: int,
                     stop_on_overlap: bool) -> list[WholeSample]:
        """:meth:`whole` for ``times[first:last]``; the moments around them only widen the rate bounds."""
        state = self._chain(times)
        poses = self.sim.bench_poses(state.xy_m, state.velocity_mps)
        step = np.broadcast_to(np.asarray(step_s, dtype=float), state.times_s.shape)
        rates = rate_bound(self.geometry, state.xy_m, poses, np.maximum(step, MIN_RATE_HORIZON_S), self.fronts)
        padded = np.concatenate((rates[:1], rates, rates[-1:]))
        widened = np.maximum(np.maximum(padded[:-2], padded[1:-1]), padded[2:])
        detection = np.maximum(detection_m, DETECTION_SHARE * (1.0 + RATE_ALLOWANCE) * widened * step)
        out, margin = [], self.margin_m
        for k in range(first, last):
            t = state.times_s[k]
            self.sim.set_pose(poses, k, kinematics=False)
            self.sim.set_detection_distance(margin + float(detection[k]))
            # Capsule distances (lower bounds) will do for the farther pairs.
            with self._pair_filter():
                self.sim.collide(exact_below_m=margin + EXACT_SHARE * float(detection[k]))
            found = self.sim.contacts()
            exact = np.ones(len(found.benches), dtype=bool) if found.exact is None else found.exact
            out.append(WholeSample(float(t), float(rates[k]), found.detection_m - margin, found.benches,
                                   found.distance_m - margin, exact))
            self._trace.append((float(t), out[-1].value))
            if found.distance_m.size:
                self._note(float(found.distance_m[0] - margin), float(t), found.benches[0])
            if stop_on_overlap and out[-1].value < 0:
                break
        return out

    def _pair_filter(self):
        """The context in which the oracle lists this scan's pairs: those of the first ``fronts`` benches, or all."""
        return contextlib.nullcontext() if self.fronts is None else self.sim.oracle.pairs_with_first(self.fronts)

    def pair_values(self, pairs: np.ndarray, times: np.ndarray) -> np.ndarray:
        """Signed distances (m) less the margin of ``pairs`` (0-based, shape (P, 2)) at ``times``, shape (T, P)."""
        return self._pair_groups([(np.asarray(pairs, dtype=int).reshape(-1, 2), np.atleast_1d(times))])[0]

    def _pair_groups(self, groups: list[tuple[np.ndarray, np.ndarray]]) -> list[np.ndarray]:
        """Signed distances less the margin of each group's pairs at its times, on one chain solve for all.

        A moment asked for by several groups (neighbouring intervals share
        their ends) is solved and posed once.
        """
        times = np.concatenate([np.asarray(t, dtype=float) for _, t in groups])
        unique, where = np.unique(times, return_inverse=True)
        benches = max(int(p.max()) for p, _ in groups) + 1
        state = self._chain(unique, benches)
        poses = self.sim.bench_poses(state.xy_m)
        out, rows = [], []
        for pairs, group_times in groups:
            out.append(np.empty((len(group_times), len(pairs))))
            rows.extend((len(out) - 1, r) for r in range(len(group_times)))
        by_moment = np.argsort(where, kind="stable")
        posed, margin = -1, self.margin_m
        distmax = PAIR_DISTMAX_M + margin
        for k in by_moment:
            if where[k] != posed:
                posed = where[k]
                self.sim.set_board_pose(poses, int(posed))
            g, r = rows[k]
            pairs = groups[g][0]
            for p, (i, j) in enumerate(pairs):
                out[g][r, p] = self.sim.board_distance(i, j, distmax) - margin
        for (pairs, group_times), values in zip(groups, out):
            best = np.unravel_index(np.argmin(values), values.shape)
            self._note(float(values[best]), float(group_times[best[0]]), pairs[best[1]])
        self.pair_samples += unique.size
        return out

    def _note(self, value: float, time_s: float, pair) -> None:
        """Keep the smallest clearance less the margin seen (with its pair) as the closest approach."""
        if self._closest is None or value < self._closest.distance_m:
            self._closest = Event(time_s, (int(pair[0]), int(pair[1])), value)

    # -- the scan ---------------------------------------------------------------------

    def scan(self, start_s: float, end_s: float, need_root: bool = True, dips: tuple["Dip", ...] = ()) -> ScanResult:
        """Find the first contact in [start_s, end_s], or certify there is none.

        Args:
          start_s, end_s: the time range (s).
          need_root: locate the first contact's time to ``ROOT_TOL_S``; if False
            the contact reported is the first sample found overlapping.
          dips: close approaches already proved free by :meth:`local_min`; a
            pair is not scanned inside its dip's window.

        Raises:
          chain.ChainError: when ``end_s`` is at or past the head's arrival at the centre.
          ScanError: when a safeguard count is exceeded.
        """
        self._closest = None
        self._dips = tuple(dips)
        self._trace = []
        pilot_times = np.linspace(start_s, end_s, max(2, PILOT_SAMPLES))
        # The pilot's rate bounds (and detection) cover intervals of the longest main step.
        detection = 1.5 * float(np.max(self.geometry.half_width_m))
        pilot = self.whole(pilot_times, MAX_STEP_S, detection, stop_on_overlap=True)
        if pilot[0].value < 0:
            i, j = pilot[0].pairs[0]
            return self._result(Event(start_s, (int(i), int(j)), float(pilot[0].value)))
        times, steps, detection = plan_whole_samples(pilot)
        samples = pilot + (self.whole(times, steps, detection, stop_on_overlap=True) if times.size else [])
        samples.sort(key=lambda w: w.time_s)
        tasks = self._classify(until_overlap(samples))
        return self._result(self._run_tasks(tasks, need_root))

    def _classify(self, samples: list[WholeSample]) -> list[PairTask]:
        """Tasks for the intervals between consecutive samples; whole samples are added where needed.

        Returns:
          the tasks in time order, up to the first sample that overlaps.
        """
        for _ in range(60):
            tasks, bad = [], []
            for k in range(len(samples) - 1):
                verdict = interval_verdict(samples[k], samples[k + 1], self._dips)
                if verdict is None:
                    bad.append(k)
                elif isinstance(verdict, PairTask):
                    tasks.append(verdict)
            if not bad:
                return tasks
            new_t, new_h, new_d = [], [], []
            for k in bad:
                a, b = samples[k], samples[k + 1]
                new_t.append(0.5 * (a.time_s + b.time_s))
                new_h.append(0.5 * (b.time_s - a.time_s))
                new_d.append(min(a.detection_m, b.detection_m))
            added = self.whole(np.array(new_t), np.array(new_h), np.array(new_d))
            samples = until_overlap(sorted(samples + added, key=lambda w: w.time_s))
        raise ScanError("whole samples could not be spaced closely enough")

    def _result(self, contact: Event | None) -> ScanResult:
        """The scan's result, its distances with the margin added back."""
        contact = self._distance(contact)
        closest = contact if contact is not None else self._distance(self._closest)
        trace = np.array(sorted(self._trace), dtype=float).reshape(-1, 2)
        return ScanResult(contact, closest, self.whole_samples, self.pair_samples,
                          (trace[:, 0], trace[:, 1] + self.margin_m))

    def _distance(self, event: Event | None) -> Event | None:
        """``event`` (its distance less the margin) with its distance (m)."""
        if event is None:
            return None
        return Event(event.time_s, event.benches, event.distance_m + self.margin_m)

    def _run_tasks(self, tasks: list[PairTask], need_root: bool) -> Event | None:
        """Resolve the tasks (in time order) together; the first contact among them, or None."""
        for _ in range(100000):
            live, groups = [], []
            for task in tasks:
                times = task.request()
                if task.outcome == "bracket":
                    break              # tasks after a sign change no longer matter
                if times is not None:
                    live.append(task)
                    groups.append((task.pairs, times))
            if not live:
                first = next((t for t in tasks if t.outcome == "bracket"), None)
                if first is None:
                    return None
                lo, hi = first.bracket
                if not need_root:
                    return first.event(hi)
                found = self._root(first, lo, hi)
                if found is not None:
                    return found
                continue                # the cover found something earlier: scan on
            for task, values in zip(live, self._pair_groups(groups)):
                task.receive(values)
        raise ScanError("the pair level did not finish")

    def _root(self, task: PairTask, lo: int, hi: int) -> Event | None:
        """The first contact in the task's bracket: the root, to ``ROOT_TOL_S``, and the cover of its left side.

        Returns the contact, or None after merging cover samples that show
        something earlier into the task (it is then scanned again).
        """
        pairs, rate = task.pairs, task.rate
        t_lo, f_lo = float(task.times[lo]), float(task.values[lo].min())

        def f(t: float) -> float:
            return float(self.pair_values(pairs, np.array([t])).min())

        root = brent_root(f, t_lo, float(task.times[hi]), f_lo, float(task.values[hi].min()), ROOT_TOL_S)
        gap = root - t_lo
        if gap > COVER_TOL_S:
            s = min(0.8 * f_lo / gap, 0.9 * rate)
            q = (rate - s) / (rate + s)
            count = math.ceil(math.log(COVER_TOL_S / gap) / math.log(q))
            if count > MAX_COVER:
                raise ScanError(f"the contact at {root} s is too tangential to cover its left side")
            cover = root - gap * q ** np.arange(1, count + 1)
            values = self.pair_values(pairs, cover)
            fc = values.min(axis=1)
            ts, fs = np.concatenate(([t_lo], cover)), np.concatenate(([f_lo], fc))
            if not (np.all(fc > 0) and np.all(fs[:-1] + fs[1:] > rate * np.diff(ts))):
                task.merge(cover, values)
                return None
        at_root = self.pair_values(pairs, np.array([root]))[0]
        p = int(np.argmin(at_root))
        return Event(float(root), (int(pairs[p][0]), int(pairs[p][1])), float(at_root[p]))

    def local_min(self, pairs: np.ndarray, lo: float, hi: float, tol_s: float = ZOOM_TOL_S) -> Event:
        """Minimise the smallest distance of ``pairs`` over [lo, hi] by zooming grids.

        A local search (for following a known close approach as a parameter
        changes); the scan itself never relies on it.

        Returns:
          the smallest distance found (m, the margin not taken off), its time and pair.
        """
        pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
        best = None
        for _ in range(100):
            grid = np.linspace(lo, hi, ZOOM_POINTS)
            values = self.pair_values(pairs, grid)
            f = values.min(axis=1)
            m = int(np.argmin(f))
            if best is None or f[m] < best.distance_m:
                p = int(np.argmin(values[m]))
                best = Event(float(grid[m]), (int(pairs[p][0]), int(pairs[p][1])), float(f[m]))
            lo, hi = grid[max(m - 1, 0)], grid[min(m + 1, ZOOM_POINTS - 1)]
            if hi - lo <= tol_s:
                break
        return self._distance(best)

    def vertex(self, found: Event, half_s: float = VERTEX_HALF_S) -> Event:
        """The moment of a smooth minimum found by :meth:`local_min`, to far better than its zoom: the vertex of
        the parabola through the pair's distances ``half_s`` (s) either side of it (kept only where the
        distance curves up there and the vertex lies between them; else ``found``)."""
        pair = np.array([found.benches])
        t = found.time_s
        # (The margin taken off all three distances leaves the parabola's vertex where it is.)
        before, at, after = self.pair_values(pair, np.array([t - half_s, t, t + half_s]))[:, 0]
        curve = before - 2.0 * at + after
        if not curve > 0:
            return found
        offset = 0.5 * half_s * (before - after) / curve
        if abs(offset) >= half_s:
            return found
        moment = t + offset
        return self._distance(Event(float(moment), found.benches,
                                    float(self.pair_values(pair, np.array([moment]))[0, 0])))
