"""The coil-in scanned on the front of the dragon (dragon_mj.proofs.coil_front): the benches it leaves out
are apart by exact distances, bench 1's walk refuses what is not kept, and the front driver measures what
the whole one does."""

from __future__ import annotations

import numpy as np
import pytest

from reference import rectangles as rect_reference
from dragon_mj import api
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.proofs import bounds
from dragon_mj.proofs.clearance import CoilScan
from dragon_mj.proofs.coil_front import KEEP_M, coil_scan
from dragon_mj.proofs.front_bounds import DISTMAX_M, benches_near_fronts
from dragon_mj.proofs.walk import certify_coil_walk

BENCHES = 600


@pytest.fixture(scope="module")
def long_dragon():
    return api.from_design(DragonDesign(benches=BENCHES))


@pytest.fixture(scope="module")
def window(long_dragon):
    """The coil-in of the long dragon until the head reaches the turn-around circle (question 3's end)."""
    coil = CoilIn(long_dragon.geometry, Scenario())
    return coil, coil.time_at_head_radius(Scenario().turn_radius_m)


def test_the_scan_keeps_the_front_of_a_long_dragon(long_dragon, window):
    coil, end = window
    scan = coil_scan(long_dragon, coil, 0.0, end)
    assert 100 < scan.geometry.benches < BENCHES
    assert scan.sim.oracle.benches == scan.geometry.benches


def test_the_benches_left_out_are_far_from_the_front_two(long_dragon, window):
    coil, end = window
    near = benches_near_fronts(coil, 0.0, end, within_m=KEEP_M)
    moments = np.linspace(0.0, end, 25)
    state = coil.states(moments)
    closest = np.inf
    for t in range(moments.size):
        rects = rect_reference.corners(long_dragon.geometry, state.xy_m[:, t])
        centres = np.array([r.mean(axis=0) for r in rects])
        for i in (0, 1):
            for j in range(near, BENCHES):
                if np.linalg.norm(centres[j] - centres[i]) < 6.0:
                    closest = min(closest, rect_reference.signed_distance(rects[i], rects[j]))
                else:
                    closest = min(closest, 6.0 - 2.0)     # farther than the boards' reach: more than 1 m
    assert closest >= KEEP_M


def test_the_walk_holds_and_refuses_a_distance_the_exact_test_does_not_keep(long_dragon, window):
    """The pairs behind where bench 1 starts stay more than KEEP_M apart; just above their smallest
    exact distance at a few moments, the walk fails."""
    coil, end = window
    g = long_dragon.geometry
    assert certify_coil_walk(g, coil, KEEP_M).proved
    behind = float(coil.path.arclength(coil.states(np.array([0.0])).u[1, 0]))
    moments = np.linspace(0.0, end, 4)
    state = coil.states(moments)
    arc = coil.path.arclength(state.u)
    closest = np.inf
    for t in range(moments.size):
        rects = rect_reference.corners(g, state.xy_m[:, t])
        centres = np.array([r.mean(axis=0) for r in rects])
        for i in np.flatnonzero(arc[:-1, t] < behind)[::4]:       # a quarter of them will do for an upper bound
            near = np.flatnonzero(np.linalg.norm(centres[i + 2:] - centres[i], axis=1) < 3.5) + i + 2
            for j in near:
                closest = min(closest, rect_reference.signed_distance(rects[i], rects[j]))
    assert KEEP_M < closest < 0.5
    assert not certify_coil_walk(g, coil, closest + 1e-3).proved


def test_the_front_driver_measures_what_the_whole_one_does(long_dragon, window):
    coil, end = window
    front = long_dragon.front(150)
    assert front.geometry.benches == 150 and front.geometry.names == long_dragon.geometry.names[:150]
    state = coil.states(np.array([0.8 * end]))
    whole_poses = long_dragon.bench_poses(state.xy_m)
    front_poses = front.bench_poses(state.xy_m[:151])
    long_dragon.set_board_pose(whole_poses)
    front.set_board_pose(front_poses)
    for i, j in [(0, 8), (1, 20), (40, 60), (3, 149)]:
        assert front.board_distance(i, j) == long_dragon.board_distance(i, j)
    assert long_dragon.front(BENCHES) is long_dragon
    assert long_dragon.front(150) is front                 # kept for the next call


def test_a_short_dragon_is_scanned_whole(dragon):
    coil = CoilIn(dragon.geometry, Scenario())
    assert coil_scan(dragon, coil, 0.0, coil.time_at_head_radius(Scenario().turn_radius_m)).sim is dragon


def _near_the_end(dragon, pitch_m: float, share: float = 0.9):
    """The coil-in at ``pitch_m`` and a moment ``share`` of the way to the head's arrival at the turn-around circle."""
    coil = CoilIn(dragon.geometry, Scenario(pitch_m=pitch_m))
    return coil, share * coil.time_at_head_radius(Scenario().turn_radius_m)


def test_the_front_pairs_are_the_whole_listings_pairs_of_the_first_two(dragon):
    coil, t = _near_the_end(dragon, 0.47)
    dragon.set_pose(dragon.bench_poses(coil.states(np.array([t])).xy_m), kinematics=False)
    dragon.set_detection_distance(0.4)
    dragon.collide()
    whole = dragon.contacts()
    with dragon.oracle.pairs_with_first(2):
        dragon.collide()
        front = dragon.contacts()
    dragon.collide()
    assert np.array_equal(dragon.contacts().benches, whole.benches)          # the filter is lifted after
    keep = whole.benches[:, 0] < 2
    assert front.benches.shape[0] == np.count_nonzero(keep) >= 5
    assert np.array_equal(front.benches, whole.benches[keep])
    assert np.array_equal(front.distance_m, whole.distance_m[keep])


def test_the_front_pairs_rate_bound_bounds_their_rates_and_no_more_than_all(dragon):
    coil, t = _near_the_end(dragon, 0.47)
    times = t + np.array([0.0, 1e-4])
    state = coil.states(times)
    poses = dragon.bench_poses(state.xy_m, state.velocity_mps)
    ours = bounds.rate_bound(dragon.geometry, state.xy_m, poses, 1.0, fronts=2)
    assert np.all(ours <= bounds.rate_bound(dragon.geometry, state.xy_m, poses, 1.0))
    rects = [rect_reference.corners(dragon.geometry, state.xy_m[:, k]) for k in range(2)]
    # The pairs that can come into contact within the horizon (the bound's), by exact distances.
    rates = [abs(rect_reference.signed_distance(rects[1][i], rects[1][j]) - d) / 1e-4
             for i in range(2) for j in range(i + 2, dragon.geometry.benches)
             if (d := rect_reference.signed_distance(rects[0][i], rects[0][j])) < 0.2]
    assert len(rates) > 2 and 0 < max(rates) <= ours[0]


@pytest.mark.parametrize("pitch_m", [0.53, 0.45035, 0.45032])
def test_the_front_pairs_scan_decides_as_the_whole_dragons_scan(dragon, pitch_m):
    # Far above (every bench near the front two: the whole driver, its front pairs), just above and just below
    # the minimum pitch (0.450337 m): a graze and a shallow contact.
    coil = CoilIn(dragon.geometry, Scenario(pitch_m=pitch_m))
    end = coil.time_at_head_radius(Scenario().turn_radius_m)
    front = coil_scan(dragon, coil, 0.0, end, fronts_only=True)
    assert front.fronts == 2
    ours = front.scan(0.0, end)
    whole = CoilScan(dragon, coil).scan(0.0, end)
    assert (ours.contact is None) == (whole.contact is None) == (pitch_m > 0.450337)
    if whole.contact is not None:
        assert ours.contact.benches == whole.contact.benches
        assert ours.contact.time_s == pytest.approx(whole.contact.time_s, abs=1e-9)
    assert ours.closest.benches == whole.closest.benches
