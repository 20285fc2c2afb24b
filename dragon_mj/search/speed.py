"""Question 5: the largest head speed on the turn-around path at which no handle exceeds the speed limit.

Every handle's speed is the head speed times a ratio that depends only on
where the head is (the chain's shape is fixed by the head's arc length), so
the answer is ``speed_limit / peak ratio``, the peak taken over every handle
and every head position from before the head enters the turn until the
tail's rear handle has left it. Before the entry every handle is on the
coil-in spiral and after the window every handle is on the coil-out spiral,
where the ratios stay near 1. A bench whose two handles lie on one arc
passes its front handle's speed on unchanged; the ratio changes where benches
straddle the joints of the path, and has a kink in time whenever a handle
crosses a joint, so the peaks sit at such kinks or between them.

Method, in the head's arc length s (m; at 1 m/s it is the time in seconds):
a vectorized scan of every handle over the whole window, a quarter of the
shortest bench apart; a finer scan (``_FINE_SAMPLES`` points) of every
bracket around a sampled local maximum that could hold the peak; then a
bounded golden-section maximisation of each remaining candidate on the
chain at a small vector of head positions, to a bracket of ``_S_TOL_M`` m.
That finds the peak; :mod:`dragon_mj.search.peak_proof` then proves, from
the path's curvature and the benches' chord geometry, that no handle's
ratio exceeds it by more than ``TOL_REL`` (1e-9) anywhere between the
scan's samples, splitting intervals where its bound does not yet close and
raising the peak where a split finds a higher one. The proof assumes what
the turn-around check proves first: every handle follows the path
continuously (:mod:`dragon_mj.search.continuity`); it refuses a turn on
which a handle walks backward.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .. import chain, tables
from ..errors import DragonError
from ..geometry import DragonGeometry
from ..scenario import Scenario
from ..turn import PIECE_NAMES, TurnMotion
from .numerics import golden_max
from .peak_proof import PeakProofError, Samples, prove_peak

# Coarse scan step in the head's arc length (m): this fraction of the shortest bench.
_SCAN_STEP_FRACTION = 1.0 / 4.0
# Points in each candidate bracket (two coarse steps) of the fine scan.
_FINE_SAMPLES = 128
# A sampled local maximum is a candidate when this many times the change over one
# sample step on either side lifts it to the best sample.
_SAFETY = 2.0
# Golden-section stops when each bracket is this narrow (m of head arc length).
_S_TOL_M = 1e-10
# Candidates whose scanned value is within this relative margin of the peak, beyond the
# Lipschitz allowance, are refined too (ties between handles on one arc, rounding).
_TIE_REL = 1e-9
# Times the scan window's end may be extended when no geometric bound applies.
_MAX_EXTEND = 8


class SpeedLimitError(DragonError, RuntimeError):
    """The speed-limit search could not bound or resolve the peak; the message says why."""


@dataclasses.dataclass(frozen=True)
class SpeedLimit:
    """The answer to question 5.

    Attributes:
      speed_limit_mps: the limit no handle may exceed (m/s).
      max_head_speed_mps: the largest head speed keeping every handle at or below it (m/s).
      peak_speed_ratio: the largest handle speed over head speed over the whole motion.
      peak_head_s_m: the head's arc length at the peak (m; 0 where the head starts the turn).
      peak_time_unit_speed_s: time of the peak with the head at 1 m/s (s; equals peak_head_s_m).
      peak_time_s: time of the peak with the head at ``max_head_speed_mps`` (s).
      peak_handle: 0-based handle index at the peak (the first of any handles tied with it).
      peak_handle_label: its name in the result tables.
      tied_handles: every handle whose ratio equals the peak to 1e-9 relative there.
      where: the path piece holding the peak handle at the peak.
      scan_window_m: (start, end) of the head's arc length scanned (m).
    """

    speed_limit_mps: float
    max_head_speed_mps: float
    peak_speed_ratio: float
    peak_head_s_m: float
    peak_time_unit_speed_s: float
    peak_time_s: float
    peak_handle: int
    peak_handle_label: str
    tied_handles: tuple[int, ...]
    where: str
    scan_window_m: tuple[float, float]

    def summary(self) -> dict:
        """Plain data for printing and summary.json: ``max_head_speed_mps``, ``peak_speed_ratio`` and where."""
        return {
            "max_head_speed_mps": self.max_head_speed_mps,
            "peak_speed_ratio": self.peak_speed_ratio,
            "speed_limit_mps": self.speed_limit_mps,
            "peak_time_s_at_1_mps": self.peak_time_unit_speed_s,
            "peak_time_s_at_max_speed": self.peak_time_s,
            "peak_handle": self.peak_handle,
            "peak_handle_label": self.peak_handle_label,
            "tied_handles": list(self.tied_handles),
            "where": self.where,
            "scan_window_m": list(self.scan_window_m),
        }


def _arc_bound_m(chord_m: np.ndarray, curvature_per_m: float) -> np.ndarray | None:
    """Longest path arc (m) under each chord when the curvature is at most ``curvature_per_m``.

    Schur's comparison theorem: a curve no more curved than a circle has a
    chord at least the circle's for the same length, so the length is at most
    2 asin(d k / 2) / k. None when a chord exceeds the circle's diameter.
    """
    half = 0.5 * chord_m * curvature_per_m
    if np.any(half >= 1.0):
        return None
    return 2.0 * np.arcsin(half) / curvature_per_m


def scan_window_m(motion: TurnMotion) -> tuple[float, float]:
    """Head arc lengths (m) from one head bench before the entry until the tail's rear handle has left the turn.

    The end is the turn's length plus a bound on the dragon's length along the
    path (:func:`_arc_bound_m` over every bench), checked on the chain. Where
    a bench is longer than the tightest circle's diameter no such bound holds:
    the end then starts at the sum of the handle distances and grows by it
    until the chain shows the tail out.

    Raises:
      SpeedLimitError: when the tail has still not left the turn after ``_MAX_EXTEND`` extensions.
    """
    d = motion.geometry.handle_distance_m
    bound = _arc_bound_m(d, motion.path.max_curvature_per_m())
    start = -float(np.max(d))
    if bound is not None:
        return start, motion.turn.length_m + float(np.sum(bound))
    extra = float(np.sum(d))
    below, end = motion.turn.length_m, motion.turn.length_m + extra
    for _ in range(_MAX_EXTEND):
        if _tail_out(motion, end):
            # Bisect for the moment the tail leaves (to _S_TOL_M is not needed: 1e-6 m will do).
            while end - below > 1e-6:
                mid = 0.5 * (below + end)
                below, end = (below, mid) if _tail_out(motion, mid) else (mid, end)
            return start, end
        below, end = end, end + extra
    raise SpeedLimitError(f"the tail has not left the turn when the head is {end:.3f} m past the entry")


def _tail_out(motion: TurnMotion, head_s_m: float) -> bool:
    """Whether the tail's rear handle is past the turn's exit when the head is at ``head_s_m`` (m)."""
    d = motion.geometry.handle_distance_m
    tail_u = chain.place_handles(motion.path, motion.path.param(np.array([head_s_m])), d)[-1, 0]
    return bool(tail_u >= motion.path.joint_u[-1])


def unit_speed_motion(geometry: DragonGeometry, scenario: Scenario) -> TurnMotion:
    """The question-4 motion with the head at 1 m/s: its times (s) are the head's arc lengths (m)
    and its handle speeds (m/s) the speed ratios."""
    return TurnMotion(geometry, dataclasses.replace(scenario, head_speed_mps=1.0))


def _ratios(motion: TurnMotion, head_s_m: np.ndarray, handles: int) -> np.ndarray:
    """Speed ratios (handle over head) of the first ``handles`` handles at head arc lengths ``head_s_m`` (m),
    on a :func:`unit_speed_motion`."""
    return motion.states(head_s_m, benches=handles - 1).speed_mps


def _candidates(ratio: np.ndarray, best: float) -> tuple[np.ndarray, np.ndarray]:
    """(handles, sample indices) of the sampled local maxima, along the last axis, that could hold the peak.

    ``ratio`` has shape (handles, blocks, samples): each block is one
    interval sampled evenly. Between samples a handle's ratio can exceed a
    sample by about the change over one sample step on either side (exactly
    so where it is piecewise linear, as at a kink); a local maximum is kept
    when that allowance, ``_SAFETY`` times, lifts it to ``best``, the best
    value sampled.
    """
    step = np.abs(np.diff(ratio, axis=-1))
    pad = np.zeros(ratio.shape[:-1] + (1,))
    change = np.maximum(np.concatenate((pad, step), axis=-1), np.concatenate((step, pad), axis=-1))
    low = np.full(ratio.shape[:-1] + (1,), -np.inf)
    before = np.concatenate((low, ratio[..., :-1]), axis=-1)
    after = np.concatenate((ratio[..., 1:], low), axis=-1)
    local = (ratio >= before) & (ratio >= after)
    keep = local & (ratio + _SAFETY * change + _TIE_REL * best >= best)
    handle, block, sample = np.nonzero(keep)
    return handle, block * ratio.shape[-1] + sample


def _refine(motion: TurnMotion, lo: np.ndarray, hi: np.ndarray, handles: int, samples: int):
    """Sample every interval [lo, hi] (m of head arc length) at ``samples`` points, ratios of ``handles`` handles.

    Returns (the candidates' handles, their brackets' lower and upper ends (m)):
    one bracket, a sample either side, per candidate local maximum.
    """
    s = np.linspace(lo, hi, samples, axis=-1)  # (intervals, samples)
    ratio = _ratios(motion, s.ravel(), handles).reshape(handles, len(lo), samples)
    handle, index = _candidates(ratio, float(ratio.max()))
    sample = index % samples
    block = index // samples
    below = s[block, np.maximum(sample - 1, 0)]
    above = s[block, np.minimum(sample + 1, samples - 1)]
    return handle, below, above


def find_speed_limit(geometry: DragonGeometry, scenario: Scenario) -> SpeedLimit:
    """The largest head speed on the question-4 path with every handle at or below ``scenario.speed_limit_mps``.

    Args:
      geometry: the dragon, read from its model.
      scenario: turn pitch, turn-around diameter, radius ratio and speed limit.

    Returns:
      The :class:`SpeedLimit`.

    Raises:
      SpeedLimitError: when the scan window cannot be bounded, or the peak cannot be proved.
    """
    motion = unit_speed_motion(geometry, scenario)
    start, end = scan_window_m(motion)
    samples = _coarse(motion, start, end)
    handle, lo, hi = _scan(motion, samples.s, samples.ratio)
    best_s, best_ratio = _maximise(motion, handle, lo, hi)
    pick = int(np.argmax(best_ratio))
    proof = _prove(motion, samples, float(best_ratio[pick]), float(best_s[pick]), int(handle[pick]))
    peak, peak_s = proof.peak_ratio, proof.peak_head_s_m
    tied, piece = _at_peak(motion, peak_s, peak, max(int(handle.max()), proof.peak_handle) + 1)
    v_max = scenario.speed_limit_mps / peak
    return SpeedLimit(
        speed_limit_mps=scenario.speed_limit_mps, max_head_speed_mps=v_max, peak_speed_ratio=peak,
        peak_head_s_m=peak_s, peak_time_unit_speed_s=peak_s, peak_time_s=peak_s / v_max,
        peak_handle=tied[0], peak_handle_label=tables.handle_names(geometry.handles)[tied[0]],
        tied_handles=tied, where=PIECE_NAMES[piece], scan_window_m=(start, end))


def _coarse(motion: TurnMotion, start: float, end: float):
    """The chain at the coarse samples over [start, end] (m), a quarter of the shortest bench apart."""
    step = float(np.min(motion.geometry.handle_distance_m)) * _SCAN_STEP_FRACTION
    s = np.linspace(start, end, int(math.ceil((end - start) / step)) + 1)
    state = motion.states(s)
    return Samples(s, state.u, state.speed_mps)


def _scan(motion: TurnMotion, s: np.ndarray, ratio: np.ndarray):
    """The candidates of the coarse samples, then the fine scan of each candidate bracket.

    Returns (candidate handles, their brackets' lower and upper ends (m)).
    """
    handle, index = _candidates(ratio[:, None, :], float(ratio.max()))
    lo, hi = s[np.maximum(index - 1, 0)], s[np.minimum(index + 1, s.size - 1)]
    blocks = np.unique(np.stack((lo, hi), axis=-1), axis=0)
    return _refine(motion, blocks[:, 0], blocks[:, 1], int(handle.max()) + 1, _FINE_SAMPLES)


def _prove(motion: TurnMotion, samples: Samples, peak: float, peak_s: float, handle: int):
    """:func:`dragon_mj.search.peak_proof.prove_peak` on the coarse samples, refining with golden sections."""
    try:
        return prove_peak(motion.path, motion.geometry.handle_distance_m, samples, peak, peak_s, handle,
                          lambda h, lo, hi: _maximise(motion, h, lo, hi))
    except PeakProofError as err:
        raise SpeedLimitError(f"the peak speed ratio could not be proved: {err}") from err


def _maximise(motion: TurnMotion, handle: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Golden-section maximum of each candidate handle's ratio on its bracket: (head arc lengths (m), ratios)."""
    handles = int(handle.max()) + 1

    def ratio_of_candidates(s: np.ndarray) -> np.ndarray:
        ratio = _ratios(motion, s, handles)
        return ratio[np.tile(handle, len(s) // len(handle)), np.arange(len(s))]

    return golden_max(ratio_of_candidates, lo, hi, _S_TOL_M)


def _at_peak(motion: TurnMotion, peak_s: float, peak: float, handles: int) -> tuple[tuple[int, ...], int]:
    """The handles (of the first ``handles``) within 1e-9 of the peak ratio at ``peak_s``, and the first one's piece."""
    state = motion.states(np.array([peak_s]), benches=handles - 1)
    tied = tuple(int(h) for h in np.flatnonzero(state.speed_mps[:, 0] >= peak * (1.0 - _TIE_REL)))
    return tied, int(motion.piece_of(state.u[tied[0], 0]))
