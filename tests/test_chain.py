"""The chain solver's whole-chain Newton (dragon_mj.kinematics.chain._whole_chain) against the safe handle-by-handle
solver, and the properties that make its answers the same whatever else is solved with them."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn import TurnMotion

SCENARIO = Scenario()


@pytest.fixture(scope="module")
def long_distances(geometry):
    """A 1,000-bench dragon's handle distances (m): the default one with 777 more body benches."""
    d = geometry.handle_distance_m
    return np.concatenate((d, np.full(777, d[1])))


@pytest.fixture
def whole_calls(monkeypatch):
    """Counts of the whole-chain solves, and of those in which every moment settled."""
    calls = {"solves": 0, "settled": 0}
    original = chain._whole_chain

    def counted(*args, **kwargs):
        out = original(*args, **kwargs)
        calls["solves"] += 1
        calls["settled"] += int(out[1].all())
        return out

    monkeypatch.setattr(chain, "_whole_chain", counted)
    return calls


def _head_u(motion, times_s):
    return motion.path.param(motion.head_s(np.asarray(times_s, dtype=float)))


def _coil(geometry):
    return CoilIn(geometry, SCENARIO)


@pytest.mark.parametrize("times_s", [[0.0], [412.0], list(np.linspace(0.0, 412.0, 13))])
def test_the_coil_in_matches_the_safe_solver(geometry, long_distances, whole_calls, times_s):
    motion = _coil(geometry)
    head = _head_u(motion, times_s)
    for d in (geometry.handle_distance_m, long_distances):
        u = chain.place_handles(motion.path, head, d)
        ref = chain.place_handles_reference(motion.path, head, d)
        assert np.max(np.abs(motion.path.point_at(u) - motion.path.point_at(ref))) <= 1e-9
        chords = np.linalg.norm(np.diff(motion.path.point_at(u), axis=0), axis=-1)
        assert np.max(np.abs(chords - d[:, None])) <= 1e-10
    assert whole_calls == {"solves": 2, "settled": 2}


def test_the_turn_around_goes_whole_from_the_head(geometry, long_distances, whole_calls):
    motion = TurnMotion(geometry, SCENARIO)
    # The head before, on and after the S-curve (benches across its joints and on its tight arcs): every
    # handle together, as the safe solver places it.
    head = _head_u(motion, [-100.0, -3.0, 0.0, 6.0, 13.0, 40.0])
    for d in (geometry.handle_distance_m, long_distances):
        u = chain.place_handles(motion.path, head, d)
        ref = chain.place_handles_reference(motion.path, head, d)
        assert np.max(np.abs(motion.path.point_at(u) - motion.path.point_at(ref))) <= 1e-9
    assert whole_calls == {"solves": 2, "settled": 2}


def test_whole_and_handle_by_handle_agree(geometry, long_distances, monkeypatch):
    motion = _coil(geometry)
    head = _head_u(motion, np.linspace(0.0, 412.0, 7))
    whole = chain.place_handles(motion.path, head, long_distances)
    monkeypatch.setattr(chain, "_WHOLE_MAX_MOMENTS", 0)
    one_by_one = chain.place_handles(motion.path, head, long_distances)
    assert np.max(np.abs(motion.path.point_at(whole) - motion.path.point_at(one_by_one))) <= 1e-12


def test_a_handle_does_not_depend_on_the_chain_behind_it(geometry, long_distances):
    motion = _coil(geometry)
    head = _head_u(motion, [3.0, 250.0, 411.0])
    full = chain.place_handles(motion.path, head, long_distances)
    for benches in (2, 5, 223):
        np.testing.assert_array_equal(chain.place_handles(motion.path, head, long_distances[:benches]),
                                      full[:benches + 1])


def test_a_moment_does_not_depend_on_the_others_solved_with_it(geometry, long_distances):
    # Bit for bit on the coil-in, where the whole chain is solved (the handle-by-handle method is not: 20 random
    # batches of 4 moments out of 20 differed from their moments solved alone there, by an ulp or so).
    motion = _coil(geometry)
    rng = np.random.default_rng(5)
    for _ in range(5):
        head = _head_u(motion, rng.uniform(0.0, 412.0, 5))
        together = chain.place_handles(motion.path, head, long_distances)
        for k in range(head.size):
            np.testing.assert_array_equal(chain.place_handles(motion.path, head[k:k + 1], long_distances)[:, 0],
                                          together[:, k])


def test_the_spiral_arc_length_inverts_each_element_on_its_own():
    from dragon_mj.kinematics.paths import spiral_arclength, spiral_theta

    b = SCENARIO.pitch_m / (2.0 * np.pi)
    s = np.random.default_rng(2).uniform(0.0, 400.0, 200)
    theta = spiral_theta(b, s)
    np.testing.assert_array_equal(theta, [spiral_theta(b, np.array(x)) for x in s])
    np.testing.assert_allclose(spiral_arclength(b, theta), s, rtol=1e-14, atol=1e-12)


def test_an_unsettled_chain_goes_handle_by_handle(geometry, monkeypatch):
    motion = _coil(geometry)
    head = _head_u(motion, [0.0, 412.0])
    d = geometry.handle_distance_m
    monkeypatch.setattr(chain, "_WHOLE_MAX_MOMENTS", 0)
    one_by_one = chain.place_handles(motion.path, head, d)
    monkeypatch.setattr(chain, "_WHOLE_MAX_MOMENTS", 48)
    monkeypatch.setattr(chain, "_WHOLE_ITER", 1)      # one step settles no handle: the whole chain is refused
    rest, ok = chain._whole_chain(motion.path, one_by_one[1], d[1:])
    assert not ok.any()
    np.testing.assert_array_equal(chain.place_handles(motion.path, head, d), one_by_one)


def test_a_root_a_winding_further_on_is_not_taken_for_the_nearest(geometry):
    motion = _coil(geometry)
    d = geometry.handle_distance_m
    head = _head_u(motion, [0.0, 250.0])
    u = chain.place_handles(motion.path, head, d)
    assert chain._nearest_on_spiral(motion.path, u, d).all()
    # Bench 50's rear handle moved to the chord's root on the next winding out (the spiral is 0.55 m from
    # itself there, so the chord comes back to 1.65 m a turn later).
    front = motion.path.point_at(u[50, 1])
    chord = lambda x: float(np.hypot(*(motion.path.point_at(np.array(x)) - front))) - d[50]
    lo, hi = u[51, 1] - 2.0 * np.pi, u[51, 1] - 2.0 * np.pi + 0.25     # the next winding, in u (inward: u = -theta)
    assert chord(lo) * chord(hi) < 0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if chord(mid) * chord(hi) > 0 else (mid, hi)
    moved = u.copy()
    moved[51, 1] = 0.5 * (lo + hi)
    assert abs(chord(moved[51, 1])) < 1e-9                            # a root, as the chain's equations see it
    np.testing.assert_array_equal(chain._nearest_on_spiral(motion.path, moved, d), [True, False])


@pytest.mark.parametrize("diameter, ratio, pitch", [(6.0, 0.6, 1.2), (9.0, 2.8, 2.2), (12.0, 1.0, 1.7)])
def test_the_turn_around_solved_whole_is_the_safe_solvers_on_other_turns(geometry, whole_calls, diameter, ratio,
                                                                          pitch):
    # Random batches of moments before, on and after other S-curves (tighter and wider arcs, other pitches).
    scenario = dataclasses.replace(SCENARIO, turn_diameter_m=diameter, radius_ratio=ratio, turn_pitch_m=pitch)
    motion = TurnMotion(geometry, scenario)
    rng = np.random.default_rng(int(10 * diameter))
    for size in (1, 17, 48):
        head = _head_u(motion, rng.uniform(-20.0, 120.0, size))
        u = chain.place_handles(motion.path, head, geometry.handle_distance_m)
        ref = chain.place_handles_reference(motion.path, head, geometry.handle_distance_m)
        assert np.max(np.abs(motion.path.point_at(u) - motion.path.point_at(ref))) <= 1e-9
    assert whole_calls == {"solves": 3, "settled": 3}           # each batch solved whole
