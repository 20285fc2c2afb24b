"""The pieces of the clearance scan's certificate (:mod:`dragon_mj.proofs.clearance`): what a scan
reports (events, dips, the result), one sample of the whole dragon, and the pair-level task that resolves
an interval for its few failing pairs by Lipschitz subdivision.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.errors import DragonError

# Pair level: the most points put in one interval per round.
SUBDIVIDE_MAX = 16
# Pair level: an interval shorter than this (s) is accepted unsplit; a contact
# hidden in it would be shallower than (rate bound) * RESOLUTION_S / 2 and
# last less than RESOLUTION_S.
RESOLUTION_S = 1e-9


class ScanError(DragonError, RuntimeError):
    """The scan could not certify an interval (a safeguard count was exceeded)."""


@dataclasses.dataclass(frozen=True)
class Event:
    """A moment of the scan: a contact or the closest approach.

    Attributes:
      time_s: the time (s).
      benches: the 0-based bench pair (i, j), i < j - 1.
      distance_m: their signed distance then (m); 0 at a contact's first moment.
    """

    time_s: float
    benches: tuple[int, int]
    distance_m: float


@dataclasses.dataclass(frozen=True)
class Dip:
    """A close approach of one pair, proved free over a window by local minimisation.

    Attributes:
      benches: the 0-based pair (i, j).
      lo_s, hi_s: the window (s).
      distance_m: the pair's smallest distance found in it (m), positive.
    """

    benches: tuple[int, int]
    lo_s: float
    hi_s: float
    distance_m: float


@dataclasses.dataclass(frozen=True)
class ScanResult:
    """What a scan of [start, end] found.

    Attributes:
      contact: the first contact (the first root of the clearance), or None when
        the benches stay apart over the whole range.
      closest: the smallest clearance seen up to the contact or the end.
      whole_samples: samples of the whole dragon (MuJoCo collision runs).
      pair_samples: moments at which single pairs were evaluated.
      trace: (times_s, clearance_m) of the whole-dragon samples, sorted by time (s, m); each clearance
        is clamped at that sample's detection distance (a pair farther apart is not listed).
    """

    contact: Event | None
    closest: Event | None
    whole_samples: int
    pair_samples: int
    trace: tuple[np.ndarray, np.ndarray] = ()


@dataclasses.dataclass
class WholeSample:
    """One sample of the whole dragon (the contact buffer)."""

    time_s: float
    rate: float                 # rate bound (m/s)
    detection_m: float
    pairs: np.ndarray           # (n, 2) 0-based, sorted by distance
    distance_m: np.ndarray      # (n,)
    exact: np.ndarray           # (n,): whether distance_m is the distance (else a lower bound)

    @property
    def value(self) -> float:
        """Clearance, clamped at the detection distance (m)."""
        return float(self.distance_m[0]) if self.distance_m.size else self.detection_m

    def bulk(self, rank: int) -> float:
        """The rank-th smallest pair distance, or the detection distance (m)."""
        return float(self.distance_m[rank - 1]) if self.distance_m.size >= rank else self.detection_m

    def lookup(self, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each pair's listed distance, or the detection distance (a lower bound) when not listed (m),
        and whether that is its distance."""
        out = np.full(len(pairs), self.detection_m)
        exact = np.zeros(len(pairs), dtype=bool)
        if self.pairs.size and len(pairs):
            key = self.pairs[:, 0] * PAIR_KEY + self.pairs[:, 1]
            want = pairs[:, 0] * PAIR_KEY + pairs[:, 1]
            order = np.argsort(key)
            pos = np.clip(np.searchsorted(key[order], want), 0, len(key) - 1)
            hit = key[order][pos] == want
            out[hit] = self.distance_m[order][pos[hit]]
            exact[hit] = self.exact[order][pos[hit]]
        return out, exact


PAIR_KEY = 1 << 20


class PairTask:
    """One interval [a, b] between whole samples, resolved for its few failing pairs.

    A small state machine driven by :meth:`CoilScan._run_tasks`: it asks for
    the times at which its pairs must be evaluated next (Lipschitz
    subdivision), and ends ``free`` (no contact in [a, b]), with a bracket
    [lo, hi] of its first sign change (every interval before lo certified),
    or, when no root is needed, with the first sample that overlaps.

    Args:
      pairs: 0-based pairs, shape (P, 2).
      a, b: the interval (s); a is known free.
      va, vb: each pair's distance at a and b, or a lower bound (m), shape (P,).
      rate: bound on the rate of change of every pair distance on [a, b] (m/s).
    """

    def __init__(self, pairs, a, b, va, vb, rate, dips=(), ends_exact=False):
        # va, vb may be lower bounds: then the first request evaluates both ends exactly.
        self._ends_exact = ends_exact
        self.pairs = pairs
        self.times = np.array([a, b], dtype=float)
        self.values = np.vstack((va, vb)).astype(float)
        self.done = np.zeros(1, dtype=bool)
        self.rate = rate
        self.dips = [d for d in dips if d.lo_s < b and d.hi_s > a]
        self.outcome: str | None = None      # "free" or "bracket"
        self.bracket: tuple[int, int] | None = None
        self._pending = None

    def _passed(self) -> np.ndarray:
        """Per interval and pair, whether the pair is certified there, shape (T-1, P)."""
        h = np.diff(self.times)[:, None]
        passed = self.done[:, None] | (self.values[:-1] + self.values[1:] > self.rate * h) | (h <= RESOLUTION_S)
        for dip in self.dips:
            col = np.flatnonzero((self.pairs[:, 0] == dip.benches[0]) & (self.pairs[:, 1] == dip.benches[1]))
            if col.size:
                inside = (self.times[:-1] >= dip.lo_s) & (self.times[1:] <= dip.hi_s)
                passed[inside, col[0]] = True
        return passed

    def request(self) -> np.ndarray | None:
        """Times (s) to evaluate next, or None once the outcome is known."""
        if self.outcome is not None:
            return None
        if not self._ends_exact:
            self._pending = self.times.copy()
            return self._pending
        passed = self._passed()
        keep = ~np.all(passed, axis=0)           # a pair certified everywhere stays so on any part
        if not np.any(keep):
            self.outcome = "free"
            return None
        if not np.all(keep):
            self.pairs, self.values, passed = self.pairs[keep], self.values[:, keep], passed[:, keep]
        negative = np.flatnonzero((self.values < 0).any(axis=1))
        # Intervals before the first negative sample must be certified; the one ending there is the bracket.
        upto = int(negative[0]) - 1 if negative.size else len(self.times) - 1
        ok = passed[:upto].all(axis=1)
        self.done[:upto] |= ok
        todo = np.flatnonzero(~ok)
        if todo.size:
            h = np.diff(self.times)
            new = []
            for i in todo:
                failing = ~passed[i]
                low = max(float(np.minimum(self.values[i, failing], self.values[i + 1, failing]).min()), 1e-15)
                m = int(np.clip(math.ceil(self.rate * h[i] / (1.5 * low)), 2, SUBDIVIDE_MAX))
                new.append(np.linspace(self.times[i], self.times[i + 1], m + 1)[1:-1])
            self._pending = np.concatenate(new)
            return self._pending
        if negative.size:
            self.outcome, self.bracket = "bracket", (upto, upto + 1)
        else:
            self.outcome = "free"
        return None

    def receive(self, values: np.ndarray) -> None:
        """Take the pair distances (m) at the requested times, shape (T, P)."""
        if not self._ends_exact:
            self.values, self._ends_exact = np.asarray(values, dtype=float).copy(), True
        else:
            self.merge(self._pending, values)
        self._pending = None

    def event(self, index: int) -> Event:
        """The sample ``index`` as an Event (its closest pair)."""
        p = int(np.argmin(self.values[index]))
        return Event(float(self.times[index]), (int(self.pairs[p][0]), int(self.pairs[p][1])),
                     float(self.values[index, p]))

    def merge(self, new_t, new_v):
        """Insert samples; an interval that gained a point is no longer certified."""
        all_t = np.concatenate((self.times, new_t))
        all_v = np.vstack((self.values, np.asarray(new_v).reshape(len(new_t), -1)))
        order = np.argsort(all_t, kind="stable")
        all_t, all_v = all_t[order], all_v[order]
        keep = np.concatenate(([True], np.diff(all_t) > 0))
        all_t, all_v = all_t[keep], all_v[keep]
        old = np.isin(all_t, self.times)
        done = np.zeros(len(all_t) - 1, dtype=bool)
        both = old[:-1] & old[1:]
        index = np.searchsorted(self.times, all_t[:-1][both])
        done[both] = self.done[np.minimum(index, len(self.done) - 1)]
        self.times, self.values, self.done = all_t, all_v, done
        self.outcome = None


def until_overlap(samples: list[WholeSample]) -> list[WholeSample]:
    """The samples up to and including the first one that shows an overlap."""
    for k, sample in enumerate(samples):
        if sample.value < 0:
            return samples[:k + 1]
    return samples
