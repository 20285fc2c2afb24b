"""The clearance scan of the turn-around stops early, and the strands' proof covers the rest: against the
full scan and the exact rectangle test."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from reference import rectangles as rect_reference
from dragon_mj import api
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.proofs.clearance import CoilScan
from dragon_mj.kinematics.turn_window import scan_window_m, unit_speed_motion
from dragon_mj.proofs.strands import alike_behind_head, certify_strands
from dragon_mj.questions.turnaround import check_turn, scan_horizon_s


def _handle_s(motion, head_s: float, handle: int) -> float:
    state = motion.states(np.array([head_s]))
    return float(motion.path.arclength(state.u[handle])[0])


@pytest.fixture(scope="module")
def default_proof(dragon):
    """The default turn's horizon, the strands' proof from it and its limits."""
    motion = unit_speed_motion(dragon.geometry, Scenario())
    start, end = scan_window_m(motion)
    horizon = scan_horizon_s(motion, start, end)
    times = np.linspace(horizon, end, int(np.ceil(end - horizon)) + 1)    # the outer pairs' part
    outer_from, inner_behind = _handle_s(motion, horizon, 1), _handle_s(motion, start, 1)
    delta = check_turn(dragon, Scenario()).min_clearance_m
    return motion, times, outer_from, inner_behind, delta


def test_the_default_scan_stops_two_windings_out_and_the_strands_are_proved(dragon, default_proof):
    motion, times, outer_from, inner_behind, delta = default_proof
    start, end = scan_window_m(motion)
    # The scan stops about a quarter of the way through the window.
    assert times[0] < 0.3 * end
    proof = certify_strands(dragon.geometry, motion, times, delta, outer_from, inner_behind, times[0])
    assert proof.proved, proof.reason
    assert proof.intervals == len(times) - 1
    assert check_turn(dragon, Scenario()).clearance_method == "front benches and bench 1's walk"


def test_the_proved_pairs_keep_their_distance_by_the_exact_rectangle_test(dragon, default_proof):
    """At moments through the proved range, every pair with an outer or inner front bench is at least
    delta apart (exact rectangle distances)."""
    motion, times, outer_from, inner_behind, delta = default_proof
    g = dragon.geometry
    rng = np.random.default_rng(7)
    moments = np.sort(rng.uniform(times[0], times[-1], 12))
    state = motion.states(moments)
    arc = motion.path.arclength(state.u)
    checked = 0
    for t in range(moments.size):
        xy = state.xy_m[:, t]
        rects = rect_reference.corners(g, xy)
        centres = np.array([r.mean(axis=0) for r in rects])
        reach = np.array([np.linalg.norm(r[0] - r[2]) / 2 for r in rects])
        fronts = np.flatnonzero((arc[:-1, t] >= outer_from) | (arc[:-1, t] < inner_behind))
        for i in fronts:
            for j in range(i + 2, g.benches):
                if np.linalg.norm(centres[i] - centres[j]) > reach[i] + reach[j] + delta:
                    continue
                checked += 1
                assert rect_reference.signed_distance(rects[i], rects[j]) >= delta
    assert checked > 100


def test_the_proof_refuses_a_distance_an_exact_test_shows_is_not_kept(dragon, default_proof):
    """Just above the exact distance of the closest outer pair at the first moment, the proof fails."""
    motion, times, outer_from, inner_behind, _ = default_proof
    g = dragon.geometry
    state = motion.states(times[:1])
    arc = motion.path.arclength(state.u)[:, 0]
    rects = rect_reference.corners(g, state.xy_m[:, 0])
    outer = np.flatnonzero(arc[:-1] >= outer_from)
    closest = min(rect_reference.signed_distance(rects[i], rects[j]) for i in outer for j in range(i + 2, g.benches))
    assert closest > 0.25
    proof = certify_strands(g, motion, times, closest + 1e-3, outer_from, inner_behind, times[0])
    assert not proof.proved and f"at {times[0]:.3f} .." in proof.reason


def test_the_early_stop_gives_the_full_scans_answer():
    """A 100-bench dragon: the check (front benches and the walk) and a full MuJoCo scan of the window agree."""
    dragon = api.from_design(DragonDesign(benches=100))
    scenario = Scenario()
    motion = unit_speed_motion(dragon.geometry, scenario)
    start, end = scan_window_m(motion)
    horizon = scan_horizon_s(motion, start, end)
    assert horizon is not None and horizon < 0.7 * end
    check = check_turn(dragon, scenario)
    scan = CoilScan(dragon, motion)
    full = scan.scan(start, end)
    assert full.contact is None
    best = scan.local_min(np.array([full.closest.benches]), full.closest.time_s - 0.5, full.closest.time_s + 0.5,
                          tol_s=1e-9)
    assert check.min_clearance_m == pytest.approx(best.distance_m, abs=1e-9)
    assert check.min_clearance_benches == tuple(b + 1 for b in best.benches)
    assert check.min_clearance_time_s == pytest.approx(best.time_s, abs=1e-6)
    assert check.clearance_method == "front benches and bench 1's walk"


def test_benches_behind_the_head_not_alike_scan_the_whole_window(dragon):
    g = dragon.geometry
    assert alike_behind_head(g)
    half = g.half_width_m.copy()
    half[5] *= 1.1
    varied = dataclasses.replace(g, half_width_m=half)
    assert not alike_behind_head(varied)
    motion = unit_speed_motion(varied, Scenario())
    assert scan_horizon_s(motion, *scan_window_m(motion)) is None


def test_every_board_stays_inside_its_swept_spiral_ranges(dragon):
    """Dense moments inside intervals of the turn (boards on the spirals and on the S-curve): every point of
    every board has rho, eta and Theta (its winding followed from the interval's start) inside the ranges
    the certificate sweeps."""
    from dragon_mj.proofs.spiral import spiral_boxes
    from dragon_mj.proofs.strands import sweep

    motion = unit_speed_motion(dragon.geometry, Scenario())
    g, p = dragon.geometry, Scenario().turn_pitch_m
    b = p / (2 * np.pi)
    for a in (-2.0, 8.0, 20.0, 150.0):
        ends = np.array([a, a + 1.0])
        state = motion.states(ends)
        swept = sweep(spiral_boxes(g, state.xy_m, state.velocity_mps, p), np.array([[1.0]]), p)
        sw = dataclasses.replace(swept, **{f.name: (tuple(x[:, 0] for x in v) if isinstance(v, tuple) else v[:, 0])
                                          for f in dataclasses.fields(swept) for v in [getattr(swept, f.name)]})
        start_angle = 0.5 * (sw.theta[0] + sw.theta[1])           # each board's Theta at the start
        inner = np.linspace(a, a + 1.0, 41)
        dense = motion.states(inner)
        previous = start_angle.copy()
        for t in range(inner.size):
            rects = rect_reference.corners(g, dense.xy_m[:, t])
            for k, r in enumerate(rects):
                # The board's corners, edge midpoints and centre.
                pts = np.vstack((r, 0.5 * (r + np.roll(r, 1, axis=0)), r.mean(axis=0, keepdims=True)))
                rho = np.hypot(pts[:, 0], pts[:, 1])
                phi = np.arctan2(pts[:, 1], pts[:, 0])
                theta = previous[k] + np.remainder(phi - previous[k] + np.pi, 2 * np.pi) - np.pi
                previous[k] = theta[-1]
                eta = rho - b * theta
                assert sw.rho_lo[k] - 1e-9 <= rho.min() and rho.max() <= sw.rho_hi[k] + 1e-9
                if sw.rho_floor[k] >= 1.0:
                    assert sw.theta_lo[k] - 1e-9 <= theta.min() and theta.max() <= sw.theta_hi[k] + 1e-9
                    assert sw.eta_lo[k] - 1e-9 <= eta.min() and eta.max() <= sw.eta_hi[k] + 1e-9


def test_front_bench_bounds_hold_against_the_exact_rectangle_distance(dragon):
    """The front benches' branch and bound rests on two bounds: capsule distances below the exact distance,
    and a rate bound above the distance's finite-difference rate (checked on the turn, S-curve included)."""
    from dragon_mj.proofs.front_bounds import FrontKinematics, front_pairs

    g = dragon.geometry
    motion = unit_speed_motion(g, Scenario())
    pi, pj = front_pairs(g.benches, 2)
    rng = np.random.default_rng(11)
    moments = np.sort(rng.uniform(-2.0, 60.0, 8))
    eps = 1e-5
    state = motion.states(np.concatenate((moments, moments - eps, moments + eps)))
    kin = FrontKinematics(g, state)
    n = moments.size
    checked = 0
    for t in range(n):
        rects = [rect_reference.corners(g, state.xy_m[:, t + k * n]) for k in range(3)]
        bound = kin.capsule_bound(pi, pj, t)
        circle = kin.circle_bound(pi, pj, t)
        rate = kin.rate(pi, pj, t)
        speeds = kin.point_speed[pi, t] + kin.point_speed[pj, t]
        for q in np.flatnonzero(bound < 1.5):
            i, j = int(pi[q]), int(pj[q])
            d = [rect_reference.signed_distance(r[i], r[j]) for r in rects]
            assert circle[q] <= d[0] + 1e-12 and bound[q] <= d[0] + 1e-12
            fd = abs(d[2] - d[1]) / (2 * eps)
            assert fd <= rate[q] * (1 + 1e-6) + 1e-9 and fd <= speeds[q] * (1 + 1e-6) + 1e-9
            checked += 1
    assert checked > 50


def test_a_wide_turns_clearance_is_the_smallest_of_a_dense_march(dragon):
    """Turn pitch 2.5 m: the benches never come near (0.69 m), the case where a scan's closest sample was a
    capsule's lower bound. The check's clearance is a measured distance, and no pair of the head or bench 2
    with one of the first 40 benches comes closer in a march every 0.2 s of the front benches' part (exact
    rectangle distances)."""
    scenario = Scenario(turn_pitch_m=2.5)
    check = check_turn(dragon, scenario)
    g = dragon.geometry
    motion = unit_speed_motion(g, scenario)
    start, end = scan_window_m(motion)
    state = motion.states(np.array([check.min_clearance_time_s]))
    rects = rect_reference.corners(g, state.xy_m[:, 0])
    i, j = (b - 1 for b in check.min_clearance_benches)
    assert rect_reference.signed_distance(rects[i], rects[j]) == pytest.approx(check.min_clearance_m, abs=1e-9)
    times = np.arange(start, scan_horizon_s(motion, start, end), 0.2)
    xy = motion.states(times, benches=40).xy_m
    smallest = np.inf
    for t in range(times.size):
        rects = [rect_reference.bench_corners(xy[k, t], np.arctan2(*(xy[k, t] - xy[k + 1, t])[::-1]),
                                              g.front_reach_m[k], g.rear_reach_m[k], g.handle_distance_m[k],
                                              g.half_width_m[k]) for k in range(40)]
        for f in (0, 1):
            for k in range(f + 2, 40):
                if np.linalg.norm(rects[f].mean(axis=0) - rects[k].mean(axis=0)) < 4.0:
                    smallest = min(smallest, rect_reference.signed_distance(rects[f], rects[k]))
    assert check.min_clearance_m <= smallest + 1e-9
    assert check.min_clearance_m > smallest - 0.01
