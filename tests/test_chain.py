"""The chain solver (its fast paths, the whole-chain Newton of dragon_mj.kinematics.chain_whole, and the safe
solver it falls back on) against an independent plain march (tests/reference/plain_chain.py), and the
properties that make its answers the same whatever else is solved with them.

The tolerance, 1e-9 m: the march brackets each handle to 1e-12 m (or a few floats), the solver's Newton
leaves less than that, and an error in a front handle moves the one behind it by about its speed ratio; over
1,000 handles the rounding so carried stays near 1e-11 m (2.4e-11 m measured), 40 times below it. A wrong
root (a winding further on, the far side of a fold) is off by more than 0.1 m, and a handle converged only
to 1e-8 m fails it.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from reference import plain_chain
from dragon_mj.kinematics import chain, chain_whole
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn import TurnMotion

SCENARIO = Scenario()
# Handles farther than this (m) from the plain march's fail (see the module docstring).
MARCH_TOL_M = 1e-9
_MARCHED: dict = {}


@pytest.fixture(scope="module")
def long_distances(geometry):
    """A 1,000-bench dragon's handle distances (m): the default one with 777 more body benches."""
    d = geometry.handle_distance_m
    return np.concatenate((d, np.full(777, d[1])))


@pytest.fixture
def whole_calls(monkeypatch):
    """Counts of the whole-chain solves, and of those in which every moment settled."""
    calls = {"solves": 0, "settled": 0}
    original = chain.whole_chain

    def counted(*args, **kwargs):
        out = original(*args, **kwargs)
        calls["solves"] += 1
        calls["settled"] += int(out[1].all())
        return out

    monkeypatch.setattr(chain, "whole_chain", counted)
    return calls


def _head_u(motion, times_s):
    return motion.path.param(motion.head_s(np.asarray(times_s, dtype=float)))


def _coil(geometry):
    return CoilIn(geometry, SCENARIO)


def _marched(reference, key, head_s: float, distances) -> np.ndarray:
    """The plain march's handle points (m), shape (H, 2), remembered per path ``key`` and head position."""
    distances = tuple(float(x) for x in distances)
    found = _MARCHED.get((key, head_s))
    if found is None or len(found[0]) < len(distances) or found[0][:len(distances)] != distances:
        found = _MARCHED[(key, head_s)] = distances, np.array(plain_chain.handle_points(reference, head_s,
                                                                                         distances))
    return found[1][:len(distances) + 1]


def _assert_marched(path, u, reference, key, head_s, distances, columns=None):
    """Every handle of ``u`` (shape (H, T), at the head positions ``head_s`` (m of the reference's arc length))
    within MARCH_TOL_M of the plain march, at the moments ``columns`` (all by default)."""
    points = path.point_at(u)
    for k in range(u.shape[1]) if columns is None else columns:
        worst = np.max(np.abs(points[:, k] - _marched(reference, key, float(head_s[k]), distances)))
        assert worst <= MARCH_TOL_M, f"moment {k}: {worst:.3g} m from the plain march"


def _coil_reference():
    return plain_chain.CoilIn(SCENARIO.pitch_m, SCENARIO.start_theta_rad)


def _turn_reference(scenario):
    return plain_chain.TurnAround(scenario.turn_pitch_m, scenario.turn_radius_m, scenario.radius_ratio)


@pytest.mark.parametrize("times_s", [[0.0], [412.0], list(np.linspace(0.0, 412.0, 13))])
def test_the_coil_in_matches_the_plain_march(geometry, long_distances, whole_calls, times_s):
    motion, reference = _coil(geometry), _coil_reference()
    head = _head_u(motion, times_s)
    walked = SCENARIO.head_speed_mps * np.asarray(times_s)     # the march's arc length: walked from the start
    for d, columns in ((geometry.handle_distance_m, None), (long_distances, sorted({0, len(times_s) // 2,
                                                                                      len(times_s) - 1}))):
        u = chain.place_handles(motion.path, head, d)
        _assert_marched(motion.path, u, reference, "coil", walked, d, columns)
        chords = np.linalg.norm(np.diff(motion.path.point_at(u), axis=0), axis=-1)
        assert np.max(np.abs(chords - d[:, None])) <= 1e-10
        # The safe solver the fast paths fall back on, too.
        _assert_marched(motion.path, chain.place_handles_reference(motion.path, head, d), reference, "coil",
                        walked, d, columns)
    assert whole_calls == {"solves": 2, "settled": 2}


def test_the_turn_around_goes_whole_from_the_head(geometry, long_distances, whole_calls):
    motion, reference = TurnMotion(geometry, SCENARIO), _turn_reference(SCENARIO)
    # The head before, on and after the S-curve (benches across its joints and on its tight arcs): every
    # handle together, where the plain march places it.
    times = np.array([-100.0, -3.0, 0.0, 6.0, 13.0, 40.0])
    head = _head_u(motion, times)
    for d, columns in ((geometry.handle_distance_m, None), (long_distances, [2, 4, 5])):
        u = chain.place_handles(motion.path, head, d)
        _assert_marched(motion.path, u, reference, "turn", motion.head_s(times), d, columns)
        _assert_marched(motion.path, chain.place_handles_reference(motion.path, head, d), reference, "turn",
                        motion.head_s(times), d, columns)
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
    from dragon_mj.kinematics.spiral import spiral_arclength, spiral_theta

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
    monkeypatch.setattr(chain_whole, "_WHOLE_ITER", 1)      # one step settles no handle: the whole chain is refused
    rest, ok = chain_whole.whole_chain(motion.path, one_by_one[1], d[1:])
    assert not ok.any()
    np.testing.assert_array_equal(chain.place_handles(motion.path, head, d), one_by_one)


def test_a_root_a_winding_further_on_is_not_taken_for_the_nearest(geometry):
    motion = _coil(geometry)
    d = geometry.handle_distance_m
    head = _head_u(motion, [0.0, 250.0])
    u = chain.place_handles(motion.path, head, d)
    assert chain_whole.nearest_on_spiral(motion.path, u, d).all()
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
    np.testing.assert_array_equal(chain_whole.nearest_on_spiral(motion.path, moved, d), [True, False])


@pytest.mark.parametrize("diameter, ratio, pitch", [(6.0, 0.6, 1.2), (9.0, 2.8, 2.2), (12.0, 1.0, 1.7)])
def test_the_turn_around_solved_whole_matches_the_plain_march_on_other_turns(geometry, whole_calls, diameter,
                                                                             ratio, pitch):
    # Random batches of moments before, on and after other S-curves (tighter and wider arcs, other pitches),
    # each solved whole; the march checks up to six moments of each (it is slow).
    scenario = dataclasses.replace(SCENARIO, turn_diameter_m=diameter, radius_ratio=ratio, turn_pitch_m=pitch)
    motion, reference = TurnMotion(geometry, scenario), _turn_reference(scenario)
    d = geometry.handle_distance_m
    rng = np.random.default_rng(int(10 * diameter))
    for size in (1, 17, 48):
        times = rng.uniform(-20.0, 120.0, size)
        head = _head_u(motion, times)
        u = chain.place_handles(motion.path, head, d)
        columns = sorted(set(np.linspace(0, size - 1, 6).astype(int)))
        _assert_marched(motion.path, u, reference, ("turn", diameter, ratio, pitch), motion.head_s(times), d,
                        columns)
        # Every moment as the safe solver places it (itself checked against the march at those moments).
        ref = chain.place_handles_reference(motion.path, head, d)
        assert np.max(np.abs(motion.path.point_at(u) - motion.path.point_at(ref))) <= 1e-9
    assert whole_calls == {"solves": 3, "settled": 3}           # each batch solved whole


def test_the_march_catches_a_handle_a_hundredth_of_a_micrometre_off(geometry):
    # The comparison above can fail: one handle moved 1e-8 m along the path (and the chain behind it with it,
    # as a solver stopped early would leave it) is caught.
    motion, reference = _coil(geometry), _coil_reference()
    d = geometry.handle_distance_m
    u = chain.place_handles(motion.path, _head_u(motion, [412.0]), d)
    _assert_marched(motion.path, u, reference, "coil", [412.0], d)
    moved = u.copy()
    moved[100:] -= 1e-8 / np.hypot(*motion.path.velocity_at(u[100]).T)      # 1e-8 m of arc behind
    with pytest.raises(AssertionError, match="from the plain march"):
        _assert_marched(motion.path, moved, reference, "coil", [412.0], d)
