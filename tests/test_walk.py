"""Bench 1's walk (dragon_mj.proofs.walk): its premise, its proof, and that it refuses what an exact test
shows is not kept."""

from __future__ import annotations

import numpy as np
import pytest

from reference import rectangles as rect_reference
from dragon_mj import api
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn_window import scan_window_m, unit_speed_motion
from dragon_mj.questions.turnaround import check_turn, scan_horizon_s
from dragon_mj.proofs.walk import WALK_BENCHES, certify_walk


def _handle_s(motion, head_s: float, handle: int) -> float:
    state = motion.states(np.array([head_s]))
    return float(motion.path.arclength(state.u[handle])[0])


def _limits(motion):
    start, end = scan_window_m(motion)
    horizon = scan_horizon_s(motion, start, end)
    benches = motion.geometry.benches
    return dict(start_s=start, horizon_s=horizon, end_s=end, inner_behind_m=_handle_s(motion, start, 1),
                outer_from_m=_handle_s(motion, horizon, 1), tail_from_m=_handle_s(motion, start, benches - 1))


@pytest.fixture(scope="module")
def default_walk(dragon):
    motion = unit_speed_motion(dragon.geometry, Scenario())
    return motion, _limits(motion), check_turn(dragon, Scenario())


def test_the_default_turn_is_proved_on_the_walk(dragon, default_walk):
    motion, limits, check = default_walk
    assert check.clearance_method == "front benches and bench 1's walk"
    proof = certify_walk(dragon.geometry, motion, delta_m=check.min_clearance_m, **limits)
    assert proof.proved, proof.reason
    # The walk runs from where the tail starts to the window's end: about the dragon's length and the window.
    assert proof.intervals > (limits["end_s"] - limits["tail_from_m"]) / 2.0 - 2


def test_a_body_bench_is_bench_1_where_bench_1_was(dragon, default_walk):
    """The premise: the benches behind body bench i at t sit where those behind bench 1 sat when its front
    handle was where bench i's is (to 1e-9 m), on the coil-in, on the turn and on the coil-out."""
    motion, limits, _ = default_walk
    path = motion.path
    rng = np.random.default_rng(3)
    moments = rng.uniform(limits["start_s"], limits["end_s"], 6)
    state = motion.states(moments)
    arc = path.arclength(state.u)
    checked = 0
    for t in range(moments.size):
        for i in rng.choice(np.arange(2, dragon.geometry.benches - WALK_BENCHES), 4, replace=False):
            target = float(arc[i, t])
            lo, hi = target, target + 10.0       # head arc lengths bracketing handle 1 at target
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                one = motion.states(np.array([mid]), benches=1)
                lo, hi = (mid, hi) if path.arclength(one.u[1])[0] < target else (lo, mid)
            then = motion.states(np.array([0.5 * (lo + hi)]), benches=WALK_BENCHES)
            here = state.xy_m[i:i + WALK_BENCHES, t]
            assert np.max(np.abs(then.xy_m[1:WALK_BENCHES + 1, 0] - here)) < 1e-8
            checked += 1
    assert checked == 24


def test_the_walk_refuses_a_distance_an_exact_test_shows_is_not_kept(dragon, default_walk):
    """Just above the smallest exact distance of the pairs the walk speaks for (inner front benches, and
    outer ones after the horizon), at a few moments, the walk fails."""
    motion, limits, check = default_walk
    g = dragon.geometry
    moments = np.linspace(limits["horizon_s"], limits["end_s"], 7)
    state = motion.states(moments)
    arc = motion.path.arclength(state.u)
    closest = np.inf
    for t in range(moments.size):
        rects = rect_reference.corners(g, state.xy_m[:, t])
        fronts = np.flatnonzero((arc[:-1, t] >= limits["outer_from_m"]) | (arc[:-1, t] < limits["inner_behind_m"]))
        centres = np.array([r.mean(axis=0) for r in rects])
        for i in fronts:
            near = np.flatnonzero(np.linalg.norm(centres[i + 2:] - centres[i], axis=1) < 4.0) + i + 2
            for j in near:
                closest = min(closest, rect_reference.signed_distance(rects[i], rects[j]))
    assert check.min_clearance_m < closest < 1.0
    assert not certify_walk(g, motion, delta_m=closest + 1e-3, **limits).proved
    assert certify_walk(g, motion, delta_m=check.min_clearance_m, **limits).proved


@pytest.mark.parametrize("scenario", [Scenario(turn_pitch_m=2.5), Scenario(turn_diameter_m=12.0),
                                      Scenario(radius_ratio=1.0)], ids=["pitch-2.5", "diameter-12", "ratio-1"])
def test_other_turns_are_proved_on_the_walk_or_by_the_strands(dragon, scenario):
    check = check_turn(dragon, scenario)
    assert check.clearance_method == "front benches and bench 1's walk"


def test_a_thousand_benches_walk_in_linear_time():
    """At 1,000 benches the walk proves what the 223-bench dragon's proves, on about four times the moments."""
    long_dragon = api.from_design(DragonDesign(benches=1000))
    motion = unit_speed_motion(long_dragon.geometry, Scenario())
    limits = _limits(motion)
    proof = certify_walk(long_dragon.geometry, motion, delta_m=0.279, **limits)
    assert proof.proved, proof.reason
    assert proof.intervals < 2.0 * (limits["end_s"] - limits["tail_from_m"]) / 2.0


def test_too_short_a_dragon_is_left_to_the_strands():
    short = api.from_design(DragonDesign(benches=WALK_BENCHES + 1))
    motion = unit_speed_motion(short.geometry, Scenario())
    limits = _limits(motion)
    proof = certify_walk(short.geometry, motion, delta_m=0.1, **limits)
    assert not proof.proved and "too few benches" in proof.reason


def test_the_front_benches_pair_only_benches_that_can_come_near(dragon, default_walk):
    """The benches the front benches' proof leaves out are farther than DISTMAX_M from benches 0 and 1, at
    moments through its window (exact rectangle distances); at 600 benches it pairs the same number."""
    from dragon_mj.proofs.front_bounds import DISTMAX_M, benches_near_fronts

    motion, limits, _ = default_walk
    g = dragon.geometry
    near = benches_near_fronts(motion, limits["start_s"], limits["horizon_s"])
    assert 20 < near < g.benches
    moments = np.linspace(limits["start_s"], limits["horizon_s"], 16)
    state = motion.states(moments)
    closest = np.inf
    for t in range(moments.size):
        rects = rect_reference.corners(g, state.xy_m[:, t])
        for i in (0, 1):
            for j in range(near, g.benches):
                closest = min(closest, rect_reference.signed_distance(rects[i], rects[j]))
    assert closest >= DISTMAX_M
    festival = api.from_design(DragonDesign(benches=600))
    festival_motion = unit_speed_motion(festival.geometry, Scenario())
    assert benches_near_fronts(festival_motion, limits["start_s"], limits["horizon_s"]) == near


def test_benches_that_differ_are_not_walked(dragon, default_walk):
    import dataclasses

    motion, limits, check = default_walk
    half = dragon.geometry.half_width_m.copy()
    half[50] *= 1.05
    varied = dataclasses.replace(dragon.geometry, half_width_m=half)
    proof = certify_walk(varied, unit_speed_motion(varied, Scenario()), delta_m=check.min_clearance_m, **limits)
    assert not proof.proved and "differ" in proof.reason
