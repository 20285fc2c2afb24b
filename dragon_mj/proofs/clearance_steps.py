"""The clearance scan's steps (:mod:`dragon_mj.proofs.clearance`): where to take whole samples between the
pilot samples, and each interval's verdict between two whole samples (free, its failing pairs, or too
long). Derivation: ``docs/proofs/clearance-scan.md``.
"""

from __future__ import annotations

import numpy as np

from dragon_mj.proofs.certify import PAIR_KEY, Dip, PairTask, WholeSample

# Relative allowance for the change of the rate bound within one interval
# between two samples (the bench twists vary on the time scale of a turn,
# seconds to a minute; intervals last at most MAX_STEP_S).
RATE_ALLOWANCE = 0.1
# Longest and shortest interval between two samples of the whole dragon (s).
MAX_STEP_S = 5.0
MIN_STEP_S = 1e-6
# Whole samples between each two pilot samples (clearance.PILOT_SAMPLES): samples whose detection
# distance lists about LISTED_TARGET pairs, spaced as far as the pairs beyond it allow (rate bounds
# widened by PLAN_MARGIN); the listed pairs that fail the test are resolved at the pair level.
LISTED_TARGET = 24
PLAN_MARGIN = 0.1
# A planned step uses this share of the longest step the detection distance allows.
STEP_SHARE = 0.9
# An interval with more failing pairs than this gets a whole sample in its middle.
MAX_FAILING_PAIRS = 64


def plan_whole_samples(pilot: list[WholeSample]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times (s) of whole samples between the pilot samples, with their steps (s) and detection distances (m).

    Between two pilot samples the detection distance (their
    ``LISTED_TARGET``-th pair distances) and the rate bound (widened by
    ``PLAN_MARGIN``) are interpolated linearly; each step is the longest
    for which the pairs beyond the detection distance stay covered. A plan
    only: where it is too long, the classification adds samples.
    """
    times, steps, detection = [], [], []
    for a, b in zip(pilot[:-1], pilot[1:]):
        span = b.time_s - a.time_s
        d_a, d_b = a.bulk(LISTED_TARGET), b.bulk(LISTED_TARGET)
        r_a, r_b = a.rate * (1.0 + PLAN_MARGIN), b.rate * (1.0 + PLAN_MARGIN)
        t, inner, h, dd = a.time_s, [], [], []
        for _ in range(100000):
            w = (t - a.time_s) / span
            d = (1 - w) * d_a + w * d_b
            step = float(np.clip(2.0 * STEP_SHARE * d / ((1.0 + RATE_ALLOWANCE) * ((1 - w) * r_a + w * r_b)),
                                 MIN_STEP_S, MAX_STEP_S))
            # Aim at the step's far end too (the rate grows and the distance shrinks along it).
            w2 = min(1.0, (t + step - a.time_s) / span)
            d2 = (1 - w2) * d_a + w2 * d_b
            step = float(np.clip(min(step, 2.0 * STEP_SHARE * min(d, d2) / ((1.0 + RATE_ALLOWANCE)
                                                              * max((1 - w) * r_a + w * r_b,
                                                                    (1 - w2) * r_a + w2 * r_b))),
                                 MIN_STEP_S, MAX_STEP_S))
            if t + step >= b.time_s - 0.25 * step:
                break
            t += step
            inner.append(t)
            h.append(step)
            dd.append(min(d, d2))
        times.append(inner)
        steps.append(h)
        detection.append(dd)
    flat = [np.array(sum(x, []), dtype=float) for x in (times, steps, detection)]
    return flat[0], flat[1], flat[2]


def interval_verdict(a: WholeSample, b: WholeSample, dips: tuple[Dip, ...]):
    """Check [a, b]: True when free, a PairTask for its failing pairs (``dips`` handed on to it), None when it
    needs whole samples."""
    h = b.time_s - a.time_s
    rate = (1.0 + RATE_ALLOWANCE) * max(a.rate, b.rate)
    budget = rate * h
    if a.detection_m + b.detection_m <= budget:
        return None
    if b.value >= 0 and a.value + b.value > budget:
        return True
    keys = np.union1d(a.pairs[:, 0] * PAIR_KEY + a.pairs[:, 1], b.pairs[:, 0] * PAIR_KEY + b.pairs[:, 1])
    pairs = np.column_stack(np.divmod(keys, PAIR_KEY))
    (va, ea), (vb, eb) = a.lookup(pairs), b.lookup(pairs)
    failing = (va + vb <= budget) | (vb < 0)
    if not np.any(failing):
        return True
    if np.count_nonzero(failing) > MAX_FAILING_PAIRS:
        return None
    return PairTask(pairs[failing], a.time_s, b.time_s, va[failing], vb[failing], rate, dips,
                    bool(np.all(ea[failing] & eb[failing])))
