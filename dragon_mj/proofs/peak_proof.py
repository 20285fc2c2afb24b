"""Proof that no handle's speed ratio exceeds the peak found, anywhere in question 5's window.

:func:`prove_peak` and :func:`prove_peak_blocks` drive the splitting rounds (:class:`_Proof`) and raise the
peak where a real sample exceeds it (:class:`_Peak`); the chains and their splitting are in
:mod:`dragon_mj.proofs.peak_chains`, the bounds in :mod:`dragon_mj.proofs.peak_bounds`. The derivation (the
chain as a cascade of bench factors; prefix, middle and suffix benches; the cut and the splits) is in
``docs/proofs/peak.md``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.kinematics.paths import CompositePath
from dragon_mj.proofs.peak_bounds import batch_bound
from dragon_mj.proofs.peak_chains import Batch, PeakProofError, Samples, cut_chain, middle_batch, split_batch

# Every ratio is proved at most the peak times (1 + TOL_REL).
TOL_REL = 1e-9
# A sample or a refinement raises the peak only when it exceeds it by more than this share (rounding of the
# ratios, about 1e-15, must not move the answer; the proof's TOL_REL covers the difference).
RAISE_REL = 1e-12
# Splitting rounds at most.
MAX_ROUNDS = 80
# A middle chain cut behind the head whose interval is narrower than this (m of the cut handle's arc
# length) and still fails is redone from the head.
MIN_CUT_WIDTH_M = 1e-6
# An interval from the head narrower than this (m) that still fails ends the proof unfinished.
MIN_WIDTH_M = 1e-12


@dataclasses.dataclass(frozen=True)
class PeakProof:
    """The outcome of :func:`prove_peak`.

    Attributes:
      peak_ratio: the largest ratio found (a real sample of the chain); every ratio in the window is
        proved at most ``peak_ratio * (1 + TOL_REL)``.
      peak_head_s_m: the head's arc length there (m).
      peak_handle: its 0-based handle.
      intervals: intervals bounded (all rounds).
      rounds: splitting rounds.
      from_head: coarse intervals whose middle chain had to be redone from the head.
    """

    peak_ratio: float
    peak_head_s_m: float
    peak_handle: int
    intervals: int
    rounds: int
    from_head: int


def prove_peak(path: CompositePath, distances_m: np.ndarray, samples: Samples, peak: float, peak_s: float,
               peak_handle: int, refine) -> PeakProof:
    """Prove that no handle's speed ratio exceeds the peak between samples, raising the peak where it does.

    Args:
      path: the turn-around path.
      distances_m: the benches' handle distances (m).
      samples: the chain at the coarse samples.
      peak, peak_s, peak_handle: the largest ratio found so far, the head's arc length there (m), its handle.
      refine: ``refine(handles, lo, hi) -> (s, ratios)``, each handle's largest ratio on [lo, hi] (m of
        head arc length) by a local search, arrays in and out.

    Returns:
      the :class:`PeakProof` (its peak at least ``peak``).

    Raises:
      PeakProofError: when a handle walks backward or an interval cannot be proved.
    """
    backward = first_backward(samples)
    if backward is not None:
        raise backward_error(samples.s, *backward)
    return prove_peak_blocks(path, distances_m, [samples], (float(samples.s[0]), float(samples.s[-1])),
                             sample_peak(samples), peak, peak_s, peak_handle, refine)


def prove_peak_blocks(path: CompositePath, distances_m: np.ndarray, blocks, window_m: tuple[float, float],
                      best_sample: tuple[float, float, int], peak: float, peak_s: float, peak_handle: int,
                      refine) -> PeakProof:
    """:func:`prove_peak` over the samples one block of moments at a time.

    Intervals between samples are bounded independently of each other, so
    the window can be proved a block of consecutive intervals after another:
    ``blocks`` yields :class:`Samples`, each beginning with the last sample of
    the one before (no interval is left out). The peak carries from block to
    block and only rises; an interval proved under a lower peak stays proved.
    The caller has checked every handle walks forward between the samples
    (:func:`first_backward`, block by block).

    Args:
      path, distances_m, peak, peak_s, peak_handle, refine: as :func:`prove_peak`.
      blocks: the blocks of samples, in order.
      window_m: the first and last samples' head arc lengths (m), over all blocks.
      best_sample: (ratio, head arc length (m), handle) of the highest sample of all blocks, the first in
        (handle, sample) order among equals (:func:`sample_peak`; it raises the peak at once if higher).

    Returns:
      the :class:`PeakProof`: ``intervals`` and ``from_head`` summed over the blocks, ``rounds`` the most.
    """
    d = np.asarray(distances_m, dtype=float)
    state = _Peak(peak, peak_s, peak_handle, refine, window_m)
    state.see(*best_sample)
    intervals = rounds = from_head = 0
    for samples in blocks:
        proof = _Proof(path, d, samples, state)
        proof.run()
        intervals, rounds = intervals + proof.intervals, max(rounds, proof.rounds)
        from_head += len(proof.redone)
    return PeakProof(state.value, state.s, state.handle, intervals, rounds, from_head)


def sample_peak(samples: Samples) -> tuple[float, float, int]:
    """(ratio, head arc length (m), handle) of the highest sample, the first in (handle, sample) order."""
    handle, k = np.unravel_index(int(np.argmax(samples.ratio)), samples.ratio.shape)
    return float(samples.ratio[handle, k]), float(samples.s[k]), int(handle)


def first_backward(samples: Samples) -> tuple[int, int] | None:
    """(handle, sample index k) of the first handle, then the first interval [k, k + 1], in which a handle's
    parameter decreases between samples; None where every handle walks forward."""
    backward = np.diff(samples.u, axis=1) < 0
    if not np.any(backward):
        return None
    handle, k = (int(v[0]) for v in np.nonzero(backward))
    return handle, k


class WalksBackwardError(PeakProofError):
    """A handle's parameter decreases between two samples: the proof needs every handle to walk forward."""


def backward_error(s: np.ndarray, handle: int, k: int) -> WalksBackwardError:
    """The refusal for a handle that walks backward between the samples at head arc lengths ``s[k]`` and
    ``s[k + 1]`` (m)."""
    return WalksBackwardError(f"handle {handle} walks backward between head arc lengths {s[k]:.6f} and "
                              f"{s[k + 1]:.6f} m: the proof needs every handle to walk forward")


class _Proof:
    """The splitting rounds of :func:`prove_peak`."""

    def __init__(self, path: CompositePath, d: np.ndarray, samples: Samples, peak: "_Peak"):
        self.path, self.d, self.samples, self.peak = path, d, samples, peak
        self.cut = cut_chain(path, samples.u, path.arclength(samples.u))
        self.redone: set[int] = set()
        self.intervals, self.rounds = samples.s.size - 1, 0

    def run(self) -> PeakProof:
        cut = self.cut
        direct = cut.K == cut.J            # no middle chain: the prefix's bound is the bound
        pending = self._from_head(np.flatnonzero(direct & (cut.log_prefix > self.peak.threshold)))
        if np.any(~direct):
            pending.append(middle_batch(self.path, self.samples.u, self.d, cut, np.flatnonzero(~direct), head_cut=False))
        while pending:
            self.rounds += 1
            if self.rounds > MAX_ROUNDS:
                raise PeakProofError(f"the speed-ratio bound did not close in {MAX_ROUNDS} rounds")
            pending, restart = self._round(pending)
            restart -= self.redone
            if restart:
                again = np.array(sorted(restart))
                pending = [b.take(np.flatnonzero(~np.isin(b.coarse, again))) for b in pending]
                pending += self._from_head(again)
            pending = [b for b in pending if b.benches.size]
        p = self.peak
        return PeakProof(p.value, p.s, p.handle, self.intervals, self.rounds, len(self.redone))

    def _from_head(self, coarse: np.ndarray) -> list[Batch]:
        """The middle chains of these sample intervals redone from the head (a list of one batch, or none)."""
        if coarse.size == 0:
            return []
        self.redone |= set(int(k) for k in coarse)
        return [middle_batch(self.path, self.samples.u, self.d, self.cut, coarse, head_cut=True)]

    def _round(self, pending: list[Batch]) -> tuple[list[Batch], set[int]]:
        """Bound every pending interval; split the failing ones. Returns (the children, the sample intervals
        to redo from the head)."""
        children, restart = [], set()
        for batch in pending:
            bound, valid = batch_bound(self.path, batch)
            self.intervals += bound.size
            fail = np.flatnonzero(bound > self.peak.threshold)
            if fail.size == 0:
                continue
            batch, valid = batch.take(fail), valid[fail]
            hopeless = self._hopeless(batch)
            restart.update(int(k) for k in batch.coarse[hopeless])
            self._check_width(batch, valid)
            keep = np.flatnonzero(~hopeless)
            if keep.size:
                split = split_batch(self.path, batch.take(keep), valid[keep])
                self.peak.offer(split)
                children.append(split)
        return children, restart

    def _hopeless(self, batch: Batch) -> np.ndarray:
        """Failing intervals of chains cut behind the head that no split can prove: the prefix's bound times a
        sample already exceeds the peak, or the interval is down to ``MIN_CUT_WIDTH_M``."""
        width = batch.right.sigma - batch.left.sigma
        top = np.maximum(batch.left.log_r.max(axis=0), batch.right.log_r.max(axis=0))
        return (batch.K > 0) & ((batch.log_prefix + top > self.peak.threshold) | (width < MIN_CUT_WIDTH_M))

    @staticmethod
    def _check_width(batch: Batch, valid: np.ndarray) -> None:
        """Raise where a failing interval from the head is down to ``MIN_WIDTH_M``."""
        stuck = np.flatnonzero((batch.K == 0) & (batch.right.sigma - batch.left.sigma < MIN_WIDTH_M))
        if stuck.size == 0:
            return
        k = stuck[0]
        where = f"near head arc length {batch.left.sigma[k]:.9f} m"
        if not valid[k]:
            raise PeakProofError(f"a bench's chord turns perpendicular to the path at one of its handles {where} "
                                 "(its rear handle stops or walks backward): the proof needs every handle to "
                                 "walk forward")
        raise PeakProofError(f"the speed-ratio bound does not close {where}")


class _Peak:
    """The peak so far; new samples from the head that exceed it are refined into a new peak.

    Args:
      value, s, handle: the peak ratio, the head's arc length there (m), its 0-based handle.
      refine: see :func:`prove_peak`.
      window_m: the first and last samples' head arc lengths (m): refinements stay inside.
    """

    REFINE_AT_MOST = 4

    def __init__(self, value: float, s: float, handle: int, refine, window_m: tuple[float, float]):
        self.value, self.s, self.handle, self.refine = value, s, handle, refine
        self.window_m = window_m

    def see(self, value: float, s: float, handle: int) -> None:
        """A real sample of the chain: it becomes the peak if it exceeds it by more than rounding."""
        if value > self.value * (1.0 + RAISE_REL):
            self.value, self.s, self.handle = value, s, handle

    @property
    def threshold(self) -> float:
        """ln of the largest ratio proved allowed: the peak times (1 + TOL_REL)."""
        return math.log(self.value) + TOL_REL

    def offer(self, batch: Batch) -> None:
        """Look at the right ends of ``batch``'s intervals (the new points) where the chain starts at the head;
        refine the highest few that exceed the peak over their neighbours' spans."""
        real = np.flatnonzero(batch.K == 0)
        if real.size == 0:
            return
        rows = np.arange(batch.right.log_r.shape[0])[:, None]
        log_r = np.where(rows <= batch.benches[None, real], batch.right.log_r[:, real], -np.inf)
        best = log_r.max(axis=0)
        above = np.flatnonzero(best > math.log(self.value) + RAISE_REL)
        if above.size == 0:
            return
        above = above[np.argsort(-best[above])][:self.REFINE_AT_MOST]
        cols = real[above]
        handles = np.argmax(log_r[:, above], axis=0)
        lo, hi = batch.left.sigma[cols], batch.right.sigma[cols]
        lo, hi = np.maximum(lo - (hi - lo), self.window_m[0]), np.minimum(hi + (hi - lo), self.window_m[1])
        found_s, found = self.refine(handles, lo, hi)
        found_s = np.concatenate((found_s, batch.right.sigma[cols]))
        found = np.concatenate((found, np.exp(best[above])))
        handles = np.concatenate((handles, handles))
        k = int(np.argmax(found))
        if found[k] > self.value * (1.0 + RAISE_REL):
            self.value, self.s, self.handle = float(found[k]), float(found_s[k]), int(handles[k])
