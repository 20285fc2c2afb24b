"""The turn-around's window in the head's arc length, and the handles that can be the fastest in it.

What questions 4 and 5 both need below them: the question-4 motion at 1 m/s (:func:`unit_speed_motion`),
the head arc lengths from before the entry until the tail has left the S-curve (:func:`scan_window_m`),
Schur's bound of a bench's arc (:func:`arc_bound_m`) and the handles up to the first one sure to be on the
coil-in (:func:`fastest_handles`; fact 1 of docs/questions/speed.md).
"""

from __future__ import annotations

import numpy as np

from dragon_mj.errors import DragonError
from dragon_mj.kinematics import chain
from dragon_mj.kinematics.benches import DragonGeometry
from dragon_mj.kinematics.nearest import CONE_LIMIT_RAD
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.scenario import Scenario

# Times the scan window's end may be extended when no geometric bound applies.
_MAX_EXTEND = 8


class TurnWindowError(DragonError, RuntimeError):
    """The tail has not left the turn however far the window's end is extended."""


def arc_bound_m(chord_m: np.ndarray, curvature_per_m: float) -> np.ndarray | None:
    """Longest path arc (m) under each chord when the curvature is at most ``curvature_per_m``.

    Schur's comparison theorem: a curve no more curved than a circle has a
    chord at least the circle's for the same length, so the length is at most
    2 asin(d k / 2) / k. None when a chord exceeds the circle's diameter.
    """
    half = 0.5 * chord_m * curvature_per_m
    if np.any(half >= 1.0):
        return None
    return 2.0 * np.arcsin(half) / curvature_per_m


def unit_speed_motion(geometry: DragonGeometry, scenario: Scenario) -> TurnMotion:
    """The question-4 motion with the head at 1 m/s: its times (s) are the head's arc lengths (m)
    and its handle speeds (m/s) the speed ratios."""
    return TurnMotion(geometry, scenario.at_head_speed(1.0))


def scan_window_m(motion: TurnMotion) -> tuple[float, float]:
    """Head arc lengths (m) from one head bench before the entry until the tail's rear handle has left the turn.

    The end is the turn's length plus a bound on the dragon's length along the
    path (:func:`arc_bound_m` over every bench), checked on the chain. Where
    a bench is longer than the tightest circle's diameter no such bound holds:
    the end then starts at the sum of the handle distances and grows by it
    until the chain shows the tail out.

    Raises:
      TurnWindowError: when the tail has still not left the turn after ``_MAX_EXTEND`` extensions.
    """
    d = motion.geometry.handle_distance_m
    bound = arc_bound_m(d, motion.path.max_curvature_per_m())
    start = -float(np.max(d))
    if bound is not None:
        return start, motion.turn.length_m + float(np.sum(bound))
    extra = float(np.sum(d))
    below, end = motion.turn.length_m, motion.turn.length_m + extra
    for _ in range(_MAX_EXTEND):
        if _tail_out(motion, end):
            # Bisect for the moment the tail leaves (to 1e-10 m is not needed: 1e-6 m will do).
            while end - below > 1e-6:
                mid = 0.5 * (below + end)
                below, end = (below, mid) if _tail_out(motion, mid) else (mid, end)
            return start, end
        below, end = end, end + extra
    raise TurnWindowError(f"the tail has not left the turn when the head is {end:.3f} m past the entry")


def _tail_out(motion: TurnMotion, head_s_m: float) -> bool:
    """Whether the tail's rear handle is past the turn's exit when the head is at ``head_s_m`` (m)."""
    d = motion.geometry.handle_distance_m
    tail_u = chain.place_handles(motion.path, motion.path.param(np.array([head_s_m])), d)[-1, 0]
    return bool(tail_u >= motion.path.joint_u[-1])


def entry_curvature(path) -> float:
    """k_in: the coil-in spiral's largest curvature (1/m), at the turn's entry (it falls outward)."""
    entry_u = float(path.joint_u[0])
    return float(np.max(np.abs(path.curvature_bounds(np.array([entry_u - 1.0]), np.array([entry_u]))[:2])))


def fastest_handles(motion: TurnMotion, head_s_m):
    """How many handles, from the head, hold the largest speed ratio at every head arc length up to
    ``head_s_m`` (m; an int for a number, an int array for an array): up to the first one sure to be on the
    coil-in there (fact 1: no handle behind it is faster), where every bench behind the head meets fact 1's
    condition on the coil-in; else all of them."""
    path, d = motion.path, np.asarray(motion.geometry.handle_distance_m, dtype=float)
    everyone = np.full(np.shape(head_s_m), d.size + 1)
    form = path.pieces[0].polar_form() if hasattr(path, "pieces") else None
    if form is None or not form[3] < 0:
        return everyone if everyone.ndim else d.size + 1          # not a spiral walked in
    k_in = entry_curvature(path)
    inside = arc_bound_m(d[1:], k_in)
    if inside is None or np.any(k_in * inside >= CONE_LIMIT_RAD):
        return everyone if everyone.ndim else d.size + 1
    behind = np.searchsorted(np.cumsum(d), np.asarray(head_s_m, dtype=float) - float(path.joint_s[0]), side="left")
    cut = np.minimum(behind + 2, d.size + 1)                   # (questions.speed's first handle behind, plus one)
    return cut if cut.ndim else int(cut)
