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
That finds the peak; :mod:`dragon_mj.proofs.peak_proof` then proves, from
the path's curvature and the benches' chord geometry, that no handle's
ratio exceeds it by more than ``TOL_REL`` (1e-9) anywhere between the
scan's samples, splitting intervals where its bound does not yet close and
raising the peak where a split finds a higher one. The proof assumes what
the turn-around check proves first: every handle follows the path
continuously (:mod:`dragon_mj.proofs.continuity`); it refuses a turn on
which a handle walks backward. The samples and the proof go a block of
moments at a time (``BLOCK_HANDLE_MOMENTS``), so the memory does not grow
with the dragon.

A long dragon: the few handles around the turn. The window is the whole
dragon passing the turn, so scanning every handle at every sample costs
handles x moments. Where benches 1 .. N-1 have one handle distance and the
path is the question's (a coil-in spiral walked inward, then the S-curve,
then a coil-out spiral walked outward), :func:`_reduced` proves the same
peak from the first few handles over the first few metres, by three facts
(F = cos(alpha) / cos(beta) a bench's factor, R_i = F_0 ... F_(i-1) handle
i's ratio; :mod:`~dragon_mj.proofs.peak_proof`):

1. Behind the turn. A bench with both handles on the coil-in spiral lies
   on an arc at most L = 2 asin(d k_in / 2) / k_in long (Schur's comparison,
   k_in the spiral's curvature at the entry, its largest), so its tangent
   turns by at most k_in L = 2 asin(d k_in / 2); below pi/2 that is
   peak_proof's suffix case at one moment: |curvature| grows toward the
   front, so F <= 1. At any moment, every bench behind the first handle on
   the coil-in is such a bench, and no handle behind that one is faster.
2. Ahead of the turn. A bench with both handles on the coil-out spiral
   (|curvature| c falling toward its front, at most k_out, the spiral's
   curvature at the exit) has, by the prefix bound, F - 1 <= |Theta|
   (c_rear - c_front) l / (6 cos(spread)) with |Theta| <= c_rear l, l <= L,
   spread <= k_out L: ln F <= A c_rear (c_rear - c_front), A = L^2 /
   (6 cos(k_out L)) (A_0 for the head bench, A_b for a body bench). The
   benches ahead of a handle K all on the coil-out follow each other (c_0 <
   c_1 < ... < c_K at their handles), and c' (c' - c) = (c'^2 - c^2) / 2 +
   (c' - c)^2 / 2, each drop c' - c at most delta = (the piece's largest
   |d curvature / ds|) L; so for every i <= K
   ln R_i <= A_0 k_out delta_0 + A_b (k_out^2 + delta_b k_out) / 2 = ln B.
3. The body as one function of its first handle. With benches 1 .. N-1
   alike, the handles behind a handle K >= 1 at position y form the same
   chain whatever the moment: R_i = R_K P_(i-K)(y), P_m(y) the ratios of
   the body chain behind y.

So, with s_e the first sample at which the head's rear handle (handle 1)
is past the exit (from the head's arc bound, checked on the chain):

* for s <= s_e the scan, the fine scan, the golden sections and the proof
  run on the first H handles only, handle H on the coil-in at s_e (found
  from the benches' chords, checked on the chain); by 1 the handles behind
  it are no faster than it, at every moment up to s_e;
* for s >= s_e, let K be the last handle past the exit (K >= 1, handle K +
  1 not past it): by 2 and 3 every ratio is at most B max(1, max_m
  P_m(x_K)), and x_K is within L of the exit (every point between a
  bench's handles is nearer its front handle than d, the rear being the
  nearest root; so the coil-out part of bench K's arc, from the exit to
  x_K, is no longer than L, by Schur's comparison). So the body chain is
  proved (by :func:`~.peak_proof.prove_peak`, its head at y over that
  stretch, cut behind its first handle on the coil-in as above) to stay at
  most peak / B: every ratio after s_e is at most the peak (times
  1 + ``TOL_REL``). That chain is the dragon's own handles 1 .. M + 1 at
  the moments handle 1 walks that stretch, which it does inside the window
  (at its end the tail is out, so handle 1 is at least (N - 1) d_b past the
  exit, and N - 1 >= M is required), so the continuity proof covers it.

The peak found up to s_e is then the peak of the whole window, proved as
the full scan proves it. It comes from the same samples (the full scan's,
up to s_e), the same candidates among the first handles and the same
golden sections, so it is the full scan's answer wherever the full scan
picks no other bracket: the tests compare the two, bit for bit, on several
dragons and turns. Where a condition fails (benches not alike, another
kind of path, a bench whose arc could turn by pi/2, a dragon too short for
the stretch, a later pass that could come near the peak, a proof that does
not close) the whole chain is scanned over the whole window instead: a
dragon whose head bench is as long as the others, say, whose later passes
do come near (or above) the head's.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.questions import tables
from dragon_mj.errors import DragonError
from dragon_mj.kinematics.benches import DragonGeometry
from dragon_mj.kinematics.nearest import CONE_LIMIT_RAD
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn import PIECE_NAMES, TurnMotion
from dragon_mj.proofs.numerics import golden_max
from dragon_mj.proofs.peak_proof import PeakProofError, Samples, WalksBackwardError, backward_error, first_backward, prove_peak, prove_peak_blocks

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
# Largest number of handle-moments (handles x samples) whose chain is held at once: the coarse scan, the fine
# scan and the proof take their samples a block of moments at a time.
BLOCK_HANDLE_MOMENTS = 250_000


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
      method: how the peak was proved over the window: "reduced" (the handles around the turn, the rest
        bounded; see the module) or "full scan" (every handle at every sample).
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
    method: str = "full scan"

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
    return TurnMotion(geometry, scenario.at_head_speed(1.0))


class _Chain:
    """The chain behind a head at arc length s (m) on ``path`` walking at 1 m/s, its benches' handle distances
    ``distances_m``: its times (s) are the head's arc lengths and its speeds the speed ratios. It answers
    ``states(s, benches)`` as :meth:`dragon_mj.kinematics.turn.TurnMotion.states` of a :func:`unit_speed_motion` does
    (the same numbers), for a dragon cut short or for the body behind any handle."""

    def __init__(self, path, distances_m: np.ndarray):
        self.path = path
        self.distances_m = np.asarray(distances_m, dtype=float)

    @property
    def handles(self) -> int:
        return self.distances_m.size + 1

    def states(self, head_s_m: np.ndarray, benches: int | None = None) -> chain.ChainState:
        head_s_m = np.atleast_1d(np.asarray(head_s_m, dtype=float))
        return chain.solve(self.path, head_s_m, self.distances_m[:benches], 1.0)


def _ratios(motion, head_s_m: np.ndarray, handles: int) -> np.ndarray:
    """Speed ratios (handle over head) of the first ``handles`` handles at head arc lengths ``head_s_m`` (m),
    on a :func:`unit_speed_motion` or a :class:`_Chain`."""
    return motion.states(head_s_m, benches=handles - 1).speed_mps


def _local_peaks(ratio: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(local maxima along the last axis, their allowance values) of ``ratio``, each row along the last
    axis one run of samples taken evenly.

    Between samples a handle's ratio can exceed a sample by about the change
    over one sample step on either side (exactly so where it is piecewise
    linear, as at a kink); the allowance value is the sample plus
    ``_SAFETY`` times that change, and a local maximum is a candidate for the
    peak when it reaches the best value sampled, ``best``, within
    ``_TIE_REL``: ``value + _TIE_REL * best >= best`` (:func:`_keep`). The
    ends of each run count as having no neighbour beyond.
    """
    step = np.abs(np.diff(ratio, axis=-1))
    pad = np.zeros(ratio.shape[:-1] + (1,))
    change = np.maximum(np.concatenate((pad, step), axis=-1), np.concatenate((step, pad), axis=-1))
    low = np.full(ratio.shape[:-1] + (1,), -np.inf)
    before = np.concatenate((low, ratio[..., :-1]), axis=-1)
    after = np.concatenate((ratio[..., 1:], low), axis=-1)
    return (ratio >= before) & (ratio >= after), ratio + _SAFETY * change


def _keep(value: np.ndarray, best: float) -> np.ndarray:
    """Which local maxima of allowance ``value`` (:func:`_local_peaks`) are candidates, ``best`` the best sample."""
    return value + _TIE_REL * best >= best


def _may_keep(value: np.ndarray, best_so_far: float) -> np.ndarray:
    """Local maxima that can still be candidates once the best sample is known, ``best_so_far`` a lower bound
    of it: :func:`_keep` only gets stricter as ``best`` grows (with a margin for rounding)."""
    return value + _TIE_REL * best_so_far >= best_so_far * (1.0 - 1e-12)


def _coarse_grid(motion: TurnMotion, start: float, end: float) -> np.ndarray:
    """The coarse samples over [start, end] (m): a quarter of the shortest bench apart from ``start``, and
    ``end`` (nearer). So the samples before the end do not depend on where the window ends: a longer dragon
    (a later end) has the same samples where its first benches are the same, the same candidates, and the
    same peak, to the bit."""
    step = float(np.min(motion.geometry.handle_distance_m)) * _SCAN_STEP_FRACTION
    grid = start + step * np.arange(int(math.ceil((end - start) / step)) + 1)
    grid[-1] = end
    return grid


class _Coarse:
    """The chain at the coarse samples ``s`` (m), solved a block of moments at a time.

    A block holds at most ``block`` handle-moments (None: all samples at
    once); each after the first begins with the last sample of the one
    before, so the blocks' intervals are all the intervals, each once. Where
    one block holds every sample it is solved once and kept; otherwise it is
    solved again for each pass over the blocks (the same numbers: the same
    samples solved together), so no more than a block is held at a time.
    """

    def __init__(self, chain_: _Chain, s: np.ndarray, block: int | None):
        self.chain, self.s = chain_, s
        self.chunk = s.size if block is None else max(2, block // chain_.handles)
        self._kept: list | None = None

    def blocks(self):
        """Yields (index of the block's first sample, :class:`Samples` of the block)."""
        if self._kept is not None:
            yield from self._kept
            return
        last_u = last_ratio = None
        for a in range(0, self.s.size, self.chunk):
            b = min(a + self.chunk, self.s.size)
            state = self.chain.states(self.s[a:b])
            u, ratio, first = state.u, state.speed_mps, a
            if a > 0:
                u = np.concatenate((last_u, u), axis=1)
                ratio = np.concatenate((last_ratio, ratio), axis=1)
                first = a - 1
            last_u, last_ratio = u[:, -1:], ratio[:, -1:]
            block = (first, Samples(self.s[first:b], u, ratio))
            if self.chunk >= self.s.size:
                self._kept = [block]
            yield block


@dataclasses.dataclass(frozen=True)
class _Scan:
    """What the proof and the fine scan need of the coarse samples, gathered block by block.

    Attributes:
      index: the sample indices of the candidate local maxima.
      handles: one more than the largest candidate handle.
      best: (ratio, head arc length (m), handle) of the highest sample (:func:`~.peak_proof.sample_peak`).
      backward: (handle, sample index) of the first handle walking backward (:func:`~.peak_proof.first_backward`),
        or None.
      last_u: every handle's parameter at the last sample.
    """

    index: np.ndarray
    handles: int
    best: tuple[float, float, int]
    backward: tuple[int, int] | None
    last_u: np.ndarray


def _scan_coarse(coarse: _Coarse) -> _Scan:
    """The candidates of the coarse samples, their highest sample and the first backward step, by blocks.

    The same as on all samples at once: a sample's candidacy needs its
    neighbours, so each block is looked at together with the sample before
    it and decides every sample but its last (the next block decides that);
    the best sample is known only at the end, so the local maxima that may
    still be candidates are kept (few: they are near the best so far) and
    filtered by it at the end.
    """
    n = coarse.s.size
    kept_h, kept_k, kept_v = np.zeros(0, dtype=int), np.zeros(0, dtype=int), np.zeros(0)
    best = (-np.inf, 0, 0)                       # (ratio, handle, sample index)
    backward = before = last_u = None
    for first, samples in coarse.blocks():
        ratio = samples.ratio
        handle, column = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
        top = (float(ratio[handle, column]), int(handle), first + int(column))
        if top[0] > best[0] or (top[0] == best[0] and top[1:] < best[1:]):
            best = top
        step = first_backward(samples)
        if step is not None and (backward is None or (step[0], first + step[1]) < backward):
            backward = (step[0], first + step[1])
        # The block with the sample before it; decided: every column whose neighbours are both there.
        ext, offset = (ratio, first) if first == 0 else (np.concatenate((before, ratio), axis=1), first - 1)
        local, value = _local_peaks(ext)
        local[:, :0 if offset == 0 else 1] = False
        if offset + ext.shape[1] < n:
            local[:, -1] = False
        h, c = np.nonzero(local)
        kept_h, kept_k = np.concatenate((kept_h, h)), np.concatenate((kept_k, c + offset))
        kept_v = np.concatenate((kept_v, value[h, c]))
        alive = _may_keep(kept_v, best[0])
        kept_h, kept_k, kept_v = kept_h[alive], kept_k[alive], kept_v[alive]
        before, last_u = ratio[:, -2:-1], samples.u[:, -1]
    keep = _keep(kept_v, best[0])
    return _Scan(kept_k[keep], int(kept_h[keep].max()) + 1, (best[0], float(coarse.s[best[2]]), best[1]),
                 backward, last_u)


def _refine(motion, lo: np.ndarray, hi: np.ndarray, handles: int, samples: int, block: int | None = None):
    """Sample every interval [lo, hi] (m of head arc length) at ``samples`` points, ratios of ``handles`` handles.

    Returns (the candidates' handles, their brackets' lower and upper ends (m)):
    one bracket, a sample either side, per candidate local maximum, in the
    order of (handle, interval, sample). The intervals are sampled a group at
    a time, at most ``block`` handle-moments (None: all at once).
    """
    per = lo.size if block is None else max(1, block // (handles * samples))
    best = -np.inf
    parts = []
    for a in range(0, lo.size, per):
        s = np.linspace(lo[a:a + per], hi[a:a + per], samples, axis=-1)  # (intervals, samples)
        ratio = _ratios(motion, s.ravel(), handles).reshape(handles, s.shape[0], samples)
        best = max(best, float(ratio.max()))
        local, value = _local_peaks(ratio)
        handle, interval, sample = np.nonzero(local)
        parts.append((handle, interval + a, sample, value[handle, interval, sample],
                      s[interval, np.maximum(sample - 1, 0)], s[interval, np.minimum(sample + 1, samples - 1)]))
    handle, interval, sample, value, below, above = (np.concatenate(column) for column in zip(*parts))
    keep = _keep(value, best)
    order = np.lexsort((sample[keep], interval[keep], handle[keep]))
    return handle[keep][order], below[keep][order], above[keep][order]


def _search(chain_: _Chain, s: np.ndarray, block: int | None):
    """The peak over the coarse samples ``s`` (m) and its proof, for the chain ``chain_``.

    A vectorized scan of every handle at the samples; a finer scan
    (``_FINE_SAMPLES`` points) of every bracket around a sampled local
    maximum that could hold the peak; a golden-section maximisation of each
    remaining candidate; then :func:`~.peak_proof.prove_peak_blocks` over the
    samples' intervals. Memory: a block of ``block`` handle-moments.

    Returns:
      (the candidates' handles, the :class:`~.peak_proof.PeakProof`, every handle's parameter at the last sample).

    Raises:
      PeakProofError: where a handle walks backward or the proof does not close.
    """
    coarse = _Coarse(chain_, s, block)
    scan = _scan_coarse(coarse)
    lo, hi = s[np.maximum(scan.index - 1, 0)], s[np.minimum(scan.index + 1, s.size - 1)]
    brackets = np.unique(np.stack((lo, hi), axis=-1), axis=0)
    handle, lo, hi = _refine(chain_, brackets[:, 0], brackets[:, 1], scan.handles, _FINE_SAMPLES, block)
    best_s, best_ratio = _maximise(chain_, handle, lo, hi)
    pick = int(np.argmax(best_ratio))
    if scan.backward is not None:
        raise backward_error(s, *scan.backward)
    proof = prove_peak_blocks(chain_.path, chain_.distances_m, (samples for _, samples in coarse.blocks()),
                              (float(s[0]), float(s[-1])), scan.best, float(best_ratio[pick]),
                              float(best_s[pick]), int(handle[pick]),
                              lambda h, a, b: _maximise(chain_, h, a, b))
    return handle, proof, scan.last_u


def find_speed_limit(geometry: DragonGeometry, scenario: Scenario, *,
                     block_handle_moments: int | None = BLOCK_HANDLE_MOMENTS, reduce: bool = True) -> SpeedLimit:
    """The largest head speed on the question-4 path with every handle at or below ``scenario.speed_limit_mps``.

    Args:
      geometry: the dragon, read from its model.
      scenario: turn pitch, turn-around diameter, radius ratio and speed limit.
      block_handle_moments: the most handle-moments whose chain is held at once (None: every sample at once;
        the same answer).
      reduce: prove the peak from the handles around the turn where the module's conditions hold (False: always
        scan every handle over the whole window; the same answer).

    Returns:
      The :class:`SpeedLimit`.

    Raises:
      SpeedLimitError: when the scan window cannot be bounded, or the peak cannot be proved.
    """
    motion = unit_speed_motion(geometry, scenario)
    start, end = scan_window_m(motion)
    s = _coarse_grid(motion, start, end)
    found = _reduced(motion, s, block_handle_moments) if reduce else None
    method = "reduced"
    if found is None:
        method = "full scan"
        try:
            found = _search(_Chain(motion.path, geometry.handle_distance_m), s, block_handle_moments)[:2]
        except PeakProofError as err:
            raise SpeedLimitError(f"the peak speed ratio could not be proved: {err}") from err
    handle, proof = found
    peak, peak_s = proof.peak_ratio, proof.peak_head_s_m
    tied, piece = _at_peak(motion, peak_s, peak, max(int(handle.max()), proof.peak_handle) + 1)
    v_max = scenario.speed_limit_mps / peak
    return SpeedLimit(
        speed_limit_mps=scenario.speed_limit_mps, max_head_speed_mps=v_max, peak_speed_ratio=peak,
        peak_head_s_m=peak_s, peak_time_unit_speed_s=peak_s, peak_time_s=peak_s / v_max,
        peak_handle=tied[0], peak_handle_label=tables.handle_names(geometry.handles)[tied[0]],
        tied_handles=tied, where=PIECE_NAMES[piece], scan_window_m=(start, end), method=method)


@dataclasses.dataclass(frozen=True)
class _Plan:
    """Where the reduced proof of the module applies: the parts it needs, from the geometry alone.

    Attributes:
      samples: coarse samples up to and with s_e (the head's rear handle past the exit there).
      handles: H + 1, the handles scanned up to s_e (handle H on the coil-in there).
      log_ahead: ln B, the bound of ln R_i for the handles on the coil-out (fact 2).
      stretch_m: (exit, exit + L): where the last handle past the exit can be (m of arc length).
      body_handles: M + 1, the body chain's handles behind a handle on that stretch (handle M on the coil-in).
    """

    samples: int
    handles: int
    log_ahead: float
    stretch_m: tuple[float, float]
    body_handles: int


def _first_handle_behind(d: np.ndarray, s_m: float) -> int:
    """The first handle sure to be behind arc length 0 when the head is at ``s_m``: a bench's arc is at least
    its chord, so handle i is at most s_m - (d_0 + ... + d_(i-1)) (m)."""
    return int(np.searchsorted(np.cumsum(d), s_m, side="left")) + 1


def _entry_curvature(path) -> float:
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
    k_in = _entry_curvature(path)
    inside = _arc_bound_m(d[1:], k_in)
    if inside is None or np.any(k_in * inside >= CONE_LIMIT_RAD):
        return everyone if everyone.ndim else d.size + 1
    behind = np.searchsorted(np.cumsum(d), np.asarray(head_s_m, dtype=float) - float(path.joint_s[0]), side="left")
    cut = np.minimum(behind + 2, d.size + 1)                   # (:func:`_first_handle_behind`, plus one)
    return cut if cut.ndim else int(cut)


def _plan(motion: TurnMotion, s: np.ndarray) -> _Plan | None:
    """The :class:`_Plan` of the reduced proof, or None where one of its conditions fails."""
    path, d = motion.path, np.asarray(motion.geometry.handle_distance_m, dtype=float)
    if d.size < 3 or not np.all(d[1:] == d[1]) or len(path.pieces) < 2:
        return None
    # Only the handle distances matter for the speeds: benches 1 .. N-1 alike in them is what fact 3 needs.
    slope = [piece.polar_form() for piece in (path.pieces[0], path.pieces[-1])]
    if slope[0] is None or slope[1] is None or not (slope[0][3] < 0 < slope[1][3]):
        return None                                  # not a spiral in, then a spiral out
    exit_u = float(path.joint_u[-1])
    k_in = _entry_curvature(path)
    k_out = float(np.max(np.abs(path.curvature_bounds(np.array([exit_u]), np.array([exit_u + 1.0]))[:2])))
    inside = _arc_bound_m(d[1:2], k_in)                  # a body bench on the coil-in (fact 1)
    outside = _arc_bound_m(d[:2], k_out)                 # the head bench and a body bench on the coil-out (fact 2)
    head = _arc_bound_m(d[:1], path.max_curvature_per_m())
    if inside is None or outside is None or head is None:
        return None
    if k_in * inside[0] >= CONE_LIMIT_RAD or np.any(k_out * outside >= CONE_LIMIT_RAD):
        return None
    exit_s = float(path.joint_s[-1])
    samples = int(np.searchsorted(s, exit_s + head[0], side="left")) + 1
    if samples >= s.size:
        return None                                  # the window ends about when the head bench leaves the turn
    handles = _first_handle_behind(d, float(s[samples - 1])) + 1
    stretch = (exit_s, exit_s + float(outside[1]))
    body_handles = _first_handle_behind(np.full(d.size, d[1]), stretch[1]) + 1
    if handles > d.size or body_handles > d.size:
        return None                                  # a short dragon: scanned whole
    # Fact 2: the head bench's term and the body benches' telescoped sum; the rate bound on [exit, exit + 1]
    # holds on the whole coil-out (it falls with rho past its peak, see CompositePath.curvature_bounds).
    rate = float(path.curvature_bounds(np.array([exit_u]), np.array([exit_u + 1.0]))[2][0])
    a_head, a_body = outside ** 2 / (6.0 * np.cos(k_out * outside))
    drop_head, drop_body = rate * outside
    log_ahead = float(a_head * k_out * drop_head + a_body * (k_out ** 2 + drop_body * k_out) / 2.0)
    return _Plan(samples, handles, log_ahead, stretch, body_handles)


def _reduced(motion: TurnMotion, s: np.ndarray, block: int | None):
    """The module's reduced proof: (the candidates' handles, the :class:`~.peak_proof.PeakProof`), or None
    where it does not apply and the whole window must be scanned.

    Raises:
      SpeedLimitError: where a handle walks backward on the samples up to s_e (the full scan would refuse the
        turn for it too).
    """
    plan = _plan(motion, s)
    if plan is None:
        return None
    path, d = motion.path, motion.geometry.handle_distance_m
    early = _Chain(path, d[:plan.handles - 1])
    try:
        handle, proof, last_u = _search(early, s[:plan.samples], block)
    except WalksBackwardError as err:
        raise SpeedLimitError(f"the peak speed ratio could not be proved: {err}") from err
    except PeakProofError:
        return None
    if not (last_u[1] >= path.joint_u[-1] and last_u[-1] <= path.joint_u[0]):
        return None                                  # the bounds' positions not confirmed by the chain
    if not _body_stays_below(path, d, plan, proof.peak_ratio / math.exp(plan.log_ahead + 1e-12)):
        return None
    return handle, proof


def _body_stays_below(path, d: np.ndarray, plan: _Plan, allowed: float) -> bool:
    """Whether the body chain behind a handle anywhere on the plan's stretch is proved to keep every ratio to
    that handle at most ``allowed`` (times 1 + ``TOL_REL``), its handles behind the last one no faster (fact 1)."""
    if not allowed >= 1.0:
        return False                                 # the handle itself has ratio 1
    body = _Chain(path, np.full(plan.body_handles - 1, d[1]))
    a, b = plan.stretch_m
    step = float(np.min(d)) * _SCAN_STEP_FRACTION
    y = np.linspace(a, b, int(math.ceil((b - a) / step)) + 1)
    state = body.states(y)
    samples = Samples(y, state.u, state.speed_mps)
    if samples.u[-1, -1] > path.joint_u[0] or first_backward(samples) is not None:
        return False
    try:
        proof = prove_peak(path, body.distances_m, samples, allowed, a, 0,
                           lambda h, lo, hi: _maximise(body, h, lo, hi))
    except PeakProofError:
        return False
    return proof.peak_ratio <= allowed


def _maximise(motion, handle: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Golden-section maximum of each candidate handle's ratio on its bracket: (head arc lengths (m), ratios);
    ``motion`` a :func:`unit_speed_motion` or a :class:`_Chain`."""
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
