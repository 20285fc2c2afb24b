"""Question 5's search for the peak speed ratio on a chain: samples, candidates, golden sections, the proof.

A vectorized scan of every handle a quarter of the shortest bench apart (:func:`coarse_grid`, a block of
moments at a time), a finer scan of every bracket around a sampled local maximum that could hold the peak,
a golden-section maximisation of each remaining candidate (:func:`maximise`), then
:func:`dragon_mj.proofs.peak_proof.prove_peak_blocks` over the samples' intervals (:func:`search`). The
method is set out in docs/questions/speed.md.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.errors import DragonError
from dragon_mj.kinematics import chain
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.proofs.numerics import golden_max
from dragon_mj.proofs.peak_proof import Samples, backward_error, first_backward, prove_peak_blocks

# Coarse scan step in the head's arc length (m): this fraction of the shortest bench.
SCAN_STEP_FRACTION = 1.0 / 4.0
# Points in each candidate bracket (two coarse steps) of the fine scan.
_FINE_SAMPLES = 128
# A sampled local maximum is a candidate when this many times the change over one
# sample step on either side lifts it to the best sample.
_SAFETY = 2.0
# Golden-section stops when each bracket is this narrow (m of head arc length).
_S_TOL_M = 1e-10
# Candidates whose scanned value is within this relative margin of the peak, beyond the
# Lipschitz allowance, are refined too (ties between handles on one arc, rounding).
TIE_REL = 1e-9
# Largest number of handle-moments (handles x samples) whose chain is held at once: the coarse scan, the fine
# scan and the proof take their samples a block of moments at a time.
BLOCK_HANDLE_MOMENTS = 250_000


class SpeedLimitError(DragonError, RuntimeError):
    """The speed-limit search could not bound or resolve the peak; the message says why."""


class UnitChain:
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
    on a :func:`unit_speed_motion` or a :class:`UnitChain`."""
    return motion.states(head_s_m, benches=handles - 1).speed_mps


def _local_peaks(ratio: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(local maxima along the last axis, their allowance values) of ``ratio``, each row along the last
    axis one run of samples taken evenly.

    Between samples a handle's ratio can exceed a sample by about the change
    over one sample step on either side (exactly so where it is piecewise
    linear, as at a kink); the allowance value is the sample plus
    ``_SAFETY`` times that change, and a local maximum is a candidate for the
    peak when it reaches the best value sampled, ``best``, within
    ``TIE_REL``: ``value + TIE_REL * best >= best`` (:func:`_keep`). The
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
    return value + TIE_REL * best >= best


def _may_keep(value: np.ndarray, best_so_far: float) -> np.ndarray:
    """Local maxima that can still be candidates once the best sample is known, ``best_so_far`` a lower bound
    of it: :func:`_keep` only gets stricter as ``best`` grows (with a margin for rounding)."""
    return value + TIE_REL * best_so_far >= best_so_far * (1.0 - 1e-12)


def coarse_grid(motion: TurnMotion, start: float, end: float) -> np.ndarray:
    """The coarse samples over [start, end] (m): a quarter of the shortest bench apart from ``start``, and
    ``end`` (nearer). So the samples before the end do not depend on where the window ends: a longer dragon
    (a later end) has the same samples where its first benches are the same, the same candidates, and the
    same peak, to the bit."""
    step = float(np.min(motion.geometry.handle_distance_m)) * SCAN_STEP_FRACTION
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

    def __init__(self, chain_: UnitChain, s: np.ndarray, block: int | None):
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


def search(chain_: UnitChain, s: np.ndarray, block: int | None):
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
    best_s, best_ratio = maximise(chain_, handle, lo, hi)
    pick = int(np.argmax(best_ratio))
    if scan.backward is not None:
        raise backward_error(s, *scan.backward)
    proof = prove_peak_blocks(chain_.path, chain_.distances_m, (samples for _, samples in coarse.blocks()),
                              (float(s[0]), float(s[-1])), scan.best, float(best_ratio[pick]),
                              float(best_s[pick]), int(handle[pick]),
                              lambda h, a, b: maximise(chain_, h, a, b))
    return handle, proof, scan.last_u


def maximise(motion, handle: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Golden-section maximum of each candidate handle's ratio on its bracket: (head arc lengths (m), ratios);
    ``motion`` a :func:`unit_speed_motion` or a :class:`UnitChain`."""
    handles = int(handle.max()) + 1

    def ratio_of_candidates(s: np.ndarray) -> np.ndarray:
        ratio = _ratios(motion, s, handles)
        return ratio[np.tile(handle, len(s) // len(handle)), np.arange(len(s))]

    return golden_max(ratio_of_candidates, lo, hi, _S_TOL_M)
