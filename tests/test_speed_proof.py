"""Question 5's peak is proved, not sampled: its bound holds on dense samples, the proved peak is the one a
dense independent march finds, and a peak hidden between two samples is found."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from reference.march import march_speed_ratios
from dragon_mj import api
from dragon_mj.kinematics import chain
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.proofs import peak_bounds
from dragon_mj.proofs.peak_bounds import interval_bounds
from dragon_mj.proofs.peak_proof import Samples, prove_peak
from dragon_mj.kinematics.turn_window import scan_window_m, unit_speed_motion
from dragon_mj.questions.speed import find_speed_limit
from dragon_mj.questions.speed.reduced import reduced_plan
from dragon_mj.questions.speed.search import UnitChain, coarse_grid, maximise

# The wide dragon with a long head bench, on the gentler S-curve it can walk.
OTHER_DESIGN = DragonDesign(width_m=0.35, hole_offset_m=0.30, head_length_m=3.0)
OTHER_TURN = Scenario(turn_pitch_m=1.8, turn_diameter_m=8.0, radius_ratio=1.2)
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


@pytest.fixture(scope="module")
def other_geometry():
    return api.from_design(OTHER_DESIGN).geometry


@pytest.fixture(scope="module")
def other_q5(other_geometry):
    return find_speed_limit(other_geometry, OTHER_TURN)


def samples(motion, s: np.ndarray) -> Samples:
    state = motion.states(s)
    return Samples(s, state.u, state.speed_mps)


def marched_peak(motion, handles: int, centre: float, half_width: float = 0.02) -> tuple[float, float]:
    """Largest ratio of the first ``handles`` handles near ``centre`` (m) by the independent arc-length march:
    1e-3 m steps over centre +- half_width, then golden sections on the best step's bracket, to 1e-9 m."""
    d = motion.geometry.handle_distance_m[:handles - 1]

    def top(s: float) -> float:
        return float(march_speed_ratios(motion.path, s, d).max())

    grid = np.arange(centre - half_width, centre + half_width + 5e-4, 1e-3)
    k = int(np.argmax([top(s) for s in grid]))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    while b - a > 1e-9:
        c, e = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
        a, b = (a, e) if top(c) >= top(e) else (c, b)
    s = 0.5 * (a + b)
    return top(s), s


@pytest.mark.parametrize("which", ["default", "other"])
def test_the_proved_peak_is_the_dense_marchs_peak(which, answers, geometry, other_geometry, other_q5):
    q5, geo, scenario = ((answers(5).detail, geometry, Scenario()) if which == "default"
                         else (other_q5, other_geometry, OTHER_TURN))
    motion = unit_speed_motion(geo, scenario)
    handles = max(q5.tied_handles) + 2
    peak, at = marched_peak(motion, handles, q5.peak_head_s_m)
    assert q5.peak_speed_ratio == pytest.approx(peak, rel=1e-10)
    assert q5.peak_head_s_m == pytest.approx(at, abs=1e-5)
    # Nothing higher anywhere in the first pass through the turn, 2 mm apart, on every handle.
    start, _ = scan_window_m(motion)
    s = np.arange(start, motion.turn.length_m + 3 * float(geo.handle_distance_m[0]), 2e-3)
    dense = max(float(motion.states(part).speed_mps.max()) for part in np.array_split(s, 20))
    assert dense <= q5.peak_speed_ratio * (1 + 1e-12)


@pytest.mark.parametrize("step, span, head_cut", [
    (None, None, False), (None, None, True),       # the coarse scan's own samples, the whole window
    (0.05, (8.0, 22.0), False), (0.05, (8.0, 22.0), True),
    (1e-3, (14.45, 14.51), False),                 # around the peak, where the bound is tight
    (0.4, (280.0, 300.0), False),                  # a late pass, the chain cut behind the coil-out prefix
])
def test_the_bound_bounds_every_ratio_on_dense_samples(geometry, step, span, head_cut):
    motion = unit_speed_motion(geometry, Scenario())
    start, end = scan_window_m(motion)
    s = (np.linspace(start, end, int(math.ceil((end - start) / (0.25 * 1.65))) + 1) if step is None
         else np.arange(span[0], span[1], step))
    ends = samples(motion, s)
    bound = interval_bounds(motion.path, geometry.handle_distance_m, ends, head_cut)
    assert np.isfinite(bound).mean() > 0.95
    between = (s[:-1, None] + np.diff(s)[:, None] * np.arange(1, 16)[None, :] / 16).ravel()
    ratio = motion.states(between).speed_mps.reshape(geometry.handles, s.size - 1, 15).max(axis=2)
    ratio = np.maximum(ratio, np.maximum(ends.ratio[:, :-1], ends.ratio[:, 1:]))
    slack = bound - np.log(ratio)
    assert slack.min() > -1e-12                    # no sample above its interval's bound (rounding aside)
    if step == 1e-3:
        assert slack[3].max() < 1e-4              # and not vacuous: near the peak it is tight


def test_the_factor_derivative_bounds_hold_along_a_bench(geometry):
    # The head bench while its rear handle crosses from arc 1 to arc 2 and its front leaves the S-curve:
    # d ln F / dx and its derivative (x the front's arc length) by finite differences, away from the kinks
    # where a handle crosses a joint, stay within the box's Gamma and Gdot, on intervals of 2 cm.
    motion = unit_speed_motion(geometry, Scenario())
    path, d = motion.path, float(geometry.handle_distance_m[0])
    front = np.linspace(11.0, 13.0, 101)
    bound = peak_bounds.factor_bounds(path, d, front[:-1], front[1:])
    assert bound.proved.all()
    h = 1e-4
    for k in range(front.size - 1):
        x = np.linspace(front[k], front[k + 1], 21)
        rear = path.arclength(chain.next_handle(path, path.param(x), d))
        joints = path.joint_s[None, :]
        smooth = np.all((np.abs(x[:, None] - joints) > 3 * h) & (np.abs(rear[:, None] - joints) > 3 * h), axis=1)
        ln_f = [np.log(peak_bounds.factor_at(path, d, x[smooth] + dx)) for dx in (-h, 0.0, h)]
        first = np.abs(ln_f[2] - ln_f[0]) / (2 * h)
        second = np.abs(ln_f[2] - 2 * ln_f[1] + ln_f[0]) / h ** 2
        assert first.max(initial=0) <= bound.gamma[k] + 1e-9      # finite differences' rounding
        assert second.max(initial=0) <= bound.gdot[k] + 1e-5
        assert bound.gdot[k] < 10 * (second.max(initial=0) + 1.0)   # and not absurdly loose


def test_a_peak_between_two_samples_is_found(answers, geometry):
    # Samples 3 m apart, the peak (14.48 m) between two of them and the best sample well below it: the
    # proof must split its way to the peak and refine it, with no help from the scan.
    q5 = answers(5).detail
    motion = unit_speed_motion(geometry, Scenario())
    start, end = scan_window_m(motion)
    s = np.arange(start, end + 3.0, 3.0)
    coarse = samples(motion, s)
    k = int(np.searchsorted(s, q5.peak_head_s_m))
    assert min(q5.peak_head_s_m - s[k - 1], s[k] - q5.peak_head_s_m) > 0.5
    best = float(coarse.ratio.max())
    assert best < 0.99 * q5.peak_speed_ratio
    handle, column = np.unravel_index(int(np.argmax(coarse.ratio)), coarse.ratio.shape)
    proof = prove_peak(motion.path, geometry.handle_distance_m, coarse, best, float(s[column]), int(handle),
                       lambda h, lo, hi: maximise(motion, h, lo, hi))
    assert proof.peak_ratio == pytest.approx(q5.peak_speed_ratio, rel=1e-12)
    assert proof.peak_head_s_m == pytest.approx(q5.peak_head_s_m, abs=1e-6)
    assert proof.peak_handle in q5.tied_handles


def test_the_proof_raises_the_peak_only_above_rounding(answers, geometry):
    # Handed the found peak, the proof keeps it to the last digit: the answers do not move.
    q5 = answers(5).detail
    motion = unit_speed_motion(geometry, Scenario())
    start, end = scan_window_m(motion)
    coarse = samples(motion, np.linspace(start, end, int(math.ceil((end - start) / (0.25 * 1.65))) + 1))
    proof = prove_peak(motion.path, geometry.handle_distance_m, coarse, q5.peak_speed_ratio, q5.peak_head_s_m,
                       q5.peak_handle, lambda h, lo, hi: maximise(motion, h, lo, hi))
    assert proof.peak_ratio == q5.peak_speed_ratio and proof.from_head == 0
    # A peak claimed 1e-6 too low is corrected upward by the proof.
    low = prove_peak(motion.path, geometry.handle_distance_m, coarse, q5.peak_speed_ratio * (1 - 1e-6),
                     q5.peak_head_s_m, q5.peak_handle, lambda h, lo, hi: maximise(motion, h, lo, hi))
    assert low.peak_ratio == pytest.approx(q5.peak_speed_ratio, rel=1e-12)



# ----------------------------------------------------------------------------- the reduced proof and the blocks

def test_the_reduced_proofs_three_facts_hold_on_dense_samples(geometry):
    # speed.py proves the peak from the handles around the turn, the others bounded by three facts; here they
    # are on every handle of the default dragon, 10 cm apart over the whole window.
    motion = unit_speed_motion(geometry, Scenario())
    path, d = motion.path, geometry.handle_distance_m
    start, end = scan_window_m(motion)
    plan = reduced_plan(motion, coarse_grid(motion, start, end))
    assert plan is not None
    s = np.arange(start, end, 0.1)
    state = motion.states(s)
    u, r = state.u, state.speed_mps
    rows, cols = np.arange(geometry.handles)[:, None], np.arange(s.size)
    # 1. Behind the first handle on the coil-in, no handle is faster than it.
    inside = u <= path.joint_u[0]
    first = np.argmax(inside, axis=0)
    behind = inside.any(axis=0)[None, :] & (rows >= first[None, :])
    assert np.all(np.where(behind, r <= r[first, cols][None, :] * (1 + 1e-12), True))
    # 2. Up to the last handle past the exit, every ratio is within the bound B (and B is not loose by much).
    past = u >= path.joint_u[-1]
    assert np.all(np.diff(past.astype(int), axis=0) <= 0)          # the handles past the exit lead
    K = past.sum(axis=0) - 1
    ahead = rows <= K[None, :]
    log_r = np.log(r)
    assert np.all(np.where(ahead, log_r, 0.0) <= plan.log_ahead)
    assert np.where(ahead, log_r, 0.0).max() > 0.2 * plan.log_ahead
    # 3. Behind a handle K >= 1 the ratios to it are the body chain's behind x_K, x_K on the plan's stretch.
    late = np.flatnonzero((K >= 1) & (K + plan.body_handles <= geometry.handles))
    x = path.arclength(u[K[late], late])
    assert plan.stretch_m[0] <= x.min() and x.max() <= plan.stretch_m[1]
    body = UnitChain(path, np.full(plan.body_handles - 1, d[1])).states(x).speed_mps
    ours = r[K[late][None, :] + np.arange(plan.body_handles)[:, None], late[None, :]] / r[K[late], late][None, :]
    np.testing.assert_allclose(ours, body, rtol=1e-9)


@pytest.mark.parametrize("which", ["default", "other"])
def test_reduced_full_and_blocked_scans_give_the_same_answer(which, answers, geometry, other_geometry, other_q5):
    # The reduced proof (the default), the full scan of every handle, and the full scan in small blocks of
    # moments (the coarse samples, the fine scan and the proof a block at a time): the same answer, bit for bit.
    reduced, geo, scenario = ((answers(5).detail, geometry, Scenario()) if which == "default"
                              else (other_q5, other_geometry, OTHER_TURN))
    assert reduced.method == "reduced"
    scans = {"unblocked": find_speed_limit(geo, scenario, reduce=False, block_handle_moments=None),
             "blocked": find_speed_limit(geo, scenario, reduce=False, block_handle_moments=20_000)}
    for name, full in scans.items():
        assert full.method == "full scan", name
        assert dataclasses.replace(full, method="reduced") == reduced, name


def test_where_the_bodys_benches_differ_the_whole_window_is_scanned(answers, geometry):
    # A tail bench 5 cm longer: the benches behind the head are not alike, so the body's chain is not one
    # function of its first handle; the whole chain is scanned, and the peak (near the head) is the same.
    d = geometry.handle_distance_m.copy()
    d[-1] += 0.05
    q5 = find_speed_limit(dataclasses.replace(geometry, handle_distance_m=d), Scenario())
    ours = answers(5).detail
    assert q5.method == "full scan"
    assert q5.max_head_speed_mps == pytest.approx(ours.max_head_speed_mps, rel=1e-15)
    assert q5.tied_handles == ours.tied_handles
    assert q5.peak_head_s_m == pytest.approx(ours.peak_head_s_m, abs=1e-6)
