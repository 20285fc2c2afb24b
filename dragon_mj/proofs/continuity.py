"""Continuity of the chain along a path: every handle follows it without a jump or a fold.

Each rear handle is the nearest root behind the handle ahead; :func:`check_continuity` certifies, interval
by interval of the head's arc length, that it stays on one branch of roots: by the tangent cone of the
stretch between the handles (less than pi/2, or pi on one arc), else by the root proved nearest and simple
at both ends and Newton's continuation between them. An interval that passes neither is split down to
``RESOLUTION_M``; one that still fails holds the discontinuity (a fold or a jump forward), reported with
the bench, the moment and its kind. Derivation: ``docs/proofs/continuity.md``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.nearest import nearest_root_proved, stretch_certified
from dragon_mj.kinematics.paths import CompositePath

# First samples: this fraction of the shortest bench apart (m of head arc length).
STEP_FRACTION = 0.25
# The fallback test (moments and continuation) is used only on intervals at most this fraction of the
# shortest bench long.
FALLBACK_FRACTION = 1.0 / 64.0
# Intervals are split down to this (m of head arc length); a failure there is a discontinuity.
RESOLUTION_M = 1e-10
# A rear handle's displacement may differ from the trapezoid rule of its speed by this share.
TRAPEZOID_SHARE = 0.25
# A discontinuity whose fold margin just before it is below this is reported as a fold.
FOLD_MARGIN = 1e-3
# Where a fold's rear handle lands: the nearest root with the front handle this much (path parameter, about
# metres) past the moment, far beyond RESOLUTION_M, where the fold's pair of roots has vanished.
FOLD_LANDING_STEP = 1e-6
# Newton iterations of the continuation test, and its agreement (parameter units, relative).
CONTINUATION_ITER = 30
CONTINUATION_TOL = 1e-9
# A failing interval is split this many ways.
SPLIT = 8
# Failing intervals split per round at most (the earliest ones).
MAX_SPLIT = 16
# Points of the path between two handles searched for where a jump lands.
JUMP_POINTS = 20001
# Splitting rounds at most.
MAX_ROUNDS = 200


@dataclasses.dataclass(frozen=True)
class Discontinuity:
    """Where a handle cannot follow the path continuously.

    Attributes:
      head_s_m: the head's arc length there (m; the moment, at 1 m/s, in seconds), to ``RESOLUTION_M``.
      bench: 0-based bench whose rear handle fails (the frontmost one there).
      kind: ``"fold"`` (the chord turns perpendicular to the path at the rear handle) or
        ``"jump"`` (another point of the path comes within the bench's handle distance).
      jump_m: how far (m, along the path; negative: backward) the nearest root moves across the moment.
      fold_margin: t_rear . e just before the moment (0 at a fold).
      speed_ratio: the rear handle's velocity along the path over the head's just before.
    """

    head_s_m: float
    bench: int
    kind: str
    jump_m: float
    fold_margin: float
    speed_ratio: float


@dataclasses.dataclass(frozen=True)
class Continuity:
    """The outcome of :func:`check_continuity`.

    Attributes:
      window_m: (start, end) of the head's arc length scanned (m).
      samples: moments evaluated.
      discontinuity: the first one, or None when every handle follows the path continuously.
    """

    window_m: tuple[float, float]
    samples: int
    discontinuity: Discontinuity | None


class _Samples:
    """The chain at sorted moments (head arc lengths, m), all handles."""

    def __init__(self, path: CompositePath, distances_m: np.ndarray, s: np.ndarray):
        self.path, self.d = path, np.asarray(distances_m, dtype=float)
        self.s = np.empty(0)
        self.u = np.empty((len(self.d) + 1, 0))
        self.ratio = np.empty((len(self.d) + 1, 0))   # signed: velocity along the path over the head's
        self.safe = np.empty(0, dtype=bool)            # solved by the safe (nearest-root) solver
        self.add(s)

    def add(self, s: np.ndarray) -> None:
        s = np.asarray(s, dtype=float)
        u = chain.place_handles(self.path, self.path.param(s), self.d)
        ratio = chain.speed_ratios(*self.path.frame_at(u), signed=True)
        all_s = np.concatenate((self.s, s))
        order = np.argsort(all_s, kind="stable")
        self.s = all_s[order]
        self.u = np.concatenate((self.u, u), axis=1)[:, order]
        self.ratio = np.concatenate((self.ratio, ratio), axis=1)[:, order]
        self.safe = np.concatenate((self.safe, np.zeros(s.size, dtype=bool)))[order]

    def resolve_safely(self, columns: np.ndarray) -> None:
        """Solve the chain at these samples again by the safe solver (the nearest root, bracketed).

        The fast solver's check of the nearest root samples the path once per
        bench; where the proof here fails, the sample is solved again before
        it is judged.
        """
        columns = np.asarray(columns, dtype=int)
        u = chain.place_handles_reference(self.path, self.u[0, columns], self.d)
        self.u[:, columns] = u
        self.ratio[:, columns] = chain.speed_ratios(*self.path.frame_at(u), signed=True)
        self.safe[columns] = True


def fold_margins(path: CompositePath, u: np.ndarray) -> np.ndarray:
    """t_rear . e of every bench at each column of handle parameters ``u`` (H, T): shape (H-1, T).

    e is the unit chord from the rear handle to the front one, t_rear the unit
    walking tangent at the rear handle; 0 at a fold, 1 for a chord along the path.
    """
    x, y, dx, dy = path.frame_at(u)
    ex, ey = x[:-1] - x[1:], y[:-1] - y[1:]
    return (ex * dx[1:] + ey * dy[1:]) / (np.hypot(ex, ey) * np.hypot(dx[1:], dy[1:]))


def check_continuity(path: CompositePath, distances_m: np.ndarray, start_m: float, end_m: float) -> Continuity:
    """Prove that every handle follows ``path`` continuously while the head walks [start_m, end_m].

    Args:
      path: the composite path (its tangent angles and largest curvature are used).
      distances_m: the benches' handle distances (m), front to back.
      start_m, end_m: the head's arc length window (m).

    Returns:
      the :class:`Continuity`, with the first discontinuity if there is one.
    """
    d = np.asarray(distances_m, dtype=float)
    kappa_per_m = path.max_curvature_per_m()
    step = STEP_FRACTION * float(d.min())
    count = max(2, int(math.ceil((end_m - start_m) / step)) + 1)
    samples = _Samples(path, d, np.linspace(start_m, end_m, count))
    # Per interval: UNKNOWN (to judge), PASSED, FAILED (waiting to be split); bench = first failing bench.
    state = np.full(count - 1, _UNKNOWN)
    bench = np.zeros(count - 1, dtype=int)
    fallback_h = FALLBACK_FRACTION * float(d.min())
    found = None  # (interval index, bench) of the discontinuity
    for _ in range(MAX_ROUNDS):
        todo = np.flatnonzero(state == _UNKNOWN)
        if todo.size:
            verdict, first = _judge(samples, todo, d, kappa_per_m, fallback_h)
            state[todo] = np.where(verdict, _PASSED, _FAILED)
            bench[todo] = first
        failing = np.flatnonzero(state == _FAILED)
        if failing.size == 0:
            break
        # A failing interval whose ends the fast solver placed is judged again on the safe solver's chain.
        ends = np.unique(np.concatenate((failing, failing + 1)))
        unsafe = ends[~samples.safe[ends]]
        if unsafe.size:
            samples.resolve_safely(unsafe)
            touched = np.zeros(state.size, dtype=bool)
            touched[np.clip(unsafe - 1, 0, state.size - 1)] = True
            touched[np.clip(unsafe, 0, state.size - 1)] = True
            state[touched & (state == _FAILED)] = _UNKNOWN
            continue
        first = int(failing[0])
        if samples.s[first + 1] - samples.s[first] <= RESOLUTION_M:
            found = (first, int(bench[first]))
            break
        # Split the long failing intervals before the first short one, and that one: a
        # discontinuity makes the intervals after it fail, and only the first matters.
        h = samples.s[failing + 1] - samples.s[failing]
        short = np.flatnonzero(h <= fallback_h)
        if short.size:
            failing = failing[:short[0] + 1]
        failing = failing[:MAX_SPLIT]
        w = np.arange(1, SPLIT) / SPLIT
        lo, hi = samples.s[failing], samples.s[failing + 1]
        old_s = samples.s.copy()
        samples.add((lo[:, None] + w[None, :] * (hi - lo)[:, None]).ravel())
        state, bench = _after_split(old_s, state, bench, samples.s)
    else:
        raise chain.ChainError("the continuity check of the turn-around did not finish")
    discontinuity = None if found is None else _describe(samples, found[0], found[1], d)
    return Continuity((float(start_m), float(end_m)), int(samples.s.size), discontinuity)


_UNKNOWN, _PASSED, _FAILED = 0, 1, 2


def _after_split(old_s: np.ndarray, state: np.ndarray, bench: np.ndarray, new_s: np.ndarray):
    """Interval states after inserting samples: an interval that gained a sample is to be judged again."""
    left = np.searchsorted(old_s, new_s[:-1], side="right") - 1
    right = np.searchsorted(old_s, new_s[1:], side="left")
    right = np.minimum(right, old_s.size - 1)
    unchanged = (right - left == 1) & (old_s[left] == new_s[:-1]) & (old_s[right] == new_s[1:])
    new_state = np.full(new_s.size - 1, _UNKNOWN)
    new_bench = np.zeros(new_s.size - 1, dtype=int)
    new_state[unchanged] = state[left[unchanged]]
    new_bench[unchanged] = bench[left[unchanged]]
    return new_state, new_bench


def _judge(samples: _Samples, intervals: np.ndarray, d: np.ndarray, kappa: float, fallback_h: float):
    """For each interval [s_k, s_k+1] (k in ``intervals``): whether it is certified, and its first bench failing."""
    path, u = samples.path, samples.u
    a, b = intervals, intervals + 1
    # The cone argument needs every handle to move forward over the interval.
    forward = np.all(u[:, b] >= u[:, a], axis=0)
    ok = stretch_certified(path, u[1:, a], u[:-1, b]) & forward[None, :]
    h = samples.s[b] - samples.s[a]
    rows, cols = np.nonzero(~ok & (h <= fallback_h)[None, :])
    if rows.size:
        ok[rows, cols] = _fallback(samples, rows, a[cols], b[cols], d, kappa)
    verdict = np.all(ok, axis=0)
    return verdict, np.where(verdict, 0, np.argmax(~ok, axis=0))


def _fallback(samples: _Samples, bench: np.ndarray, a: np.ndarray, b: np.ndarray, d: np.ndarray,
              kappa: float) -> np.ndarray:
    """Moments-and-continuation test of bench ``bench``'s rear handle on intervals [a, b] (sample indices)."""
    path, u, ratio, s = samples.path, samples.u, samples.ratio, samples.s
    dist = d[bench]
    ok = nearest_root_proved(path, u[bench, a], u[bench + 1, a], dist, kappa)
    ok &= nearest_root_proved(path, u[bench, b], u[bench + 1, b], dist, kappa)
    # Newton's iteration from the earlier rear position, the front handle at its later position.
    fx, fy, _, _ = path.frame_at(u[bench, b])
    x = u[bench + 1, a].copy()
    d2 = dist * dist
    for _ in range(CONTINUATION_ITER):
        px, py, dx, dy = path.frame_at(x)
        cx, cy = px - fx, py - fy
        with np.errstate(divide="ignore", invalid="ignore"):
            x = x - (cx * cx + cy * cy - d2) / (2.0 * (cx * dx + cy * dy))
    target = u[bench + 1, b]
    ok &= np.abs(x - target) <= CONTINUATION_TOL * np.maximum(1.0, np.abs(target))
    # The displacement along the path against the trapezoid rule of the (signed) speed ratio.
    moved = path.arclength(u[bench + 1, b]) - path.arclength(u[bench + 1, a])
    expected = 0.5 * (ratio[bench + 1, a] + ratio[bench + 1, b]) * (s[b] - s[a])
    ok &= np.abs(moved - expected) <= TRAPEZOID_SHARE * np.abs(expected) + 1e-12
    return ok


def _describe(samples: _Samples, k: int, bench: int, d: np.ndarray) -> Discontinuity:
    """The discontinuity in the interval [s_k, s_k+1] at ``bench``'s rear handle."""
    path, u = samples.path, samples.u
    front_after, rear_before = u[bench, k + 1], u[bench + 1, k]
    margin = float(fold_margins(path, u[bench:bench + 2, k:k + 1])[0, 0])
    kind = "fold" if margin < FOLD_MARGIN else "jump"
    if kind == "fold":
        # The branch ends: the nearest root is then further behind. The sample after the moment is within
        # RESOLUTION_M of it and can still hold the vanishing pair of roots: look a little later.
        landing = chain.next_handle(path, np.array([front_after + FOLD_LANDING_STEP]), float(d[bench]))[0]
    else:
        # A nearer root is born where the path between the handles reaches the handle distance:
        # the highest local maximum of the distance from the front handle.
        fx, fy, _, _ = path.frame_at(np.array(front_after))
        grid = np.linspace(rear_before, front_after, JUMP_POINTS)
        gx, gy, _, _ = path.frame_at(grid)
        reach = np.hypot(gx - fx, gy - fy)
        peak = (reach[1:-1] >= reach[:-2]) & (reach[1:-1] >= reach[2:])
        landing = grid[1:-1][np.flatnonzero(peak)[np.argmax(reach[1:-1][peak])]] if np.any(peak) else rear_before
    jump = float(path.arclength(landing) - path.arclength(rear_before))
    return Discontinuity(float(samples.s[k + 1]), int(bench), kind, jump, margin, float(samples.ratio[bench + 1, k]))
