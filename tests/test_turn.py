"""Question 4: the S-shaped turn-around path and the motion on it, against the reference values of docs/problem.md and properties."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dragon_mj.kinematics import chain
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn import TurnError, TurnMotion, build_turn, lengths_by_ratio, turn_path
from reference import march

SCENARIO = Scenario()


@pytest.fixture(scope="module")
def q4(geometry):
    motion = TurnMotion(geometry, SCENARIO)
    return motion, motion.states(SCENARIO.q4_times_s())


def closed_form(pitch: float, radius: float) -> tuple[float, float]:
    """r1 + r2 and the angle each arc sweeps, from the entry angle theta = 2 pi R / p alone.

    With the normal n and entry point A at polar angle theta, A.n = -R theta / sqrt(1 + theta^2), so
    r1 + r2 = R^2 / (-A.n) = R sqrt(1 + theta^2) / theta, and cos(sweep) = (1 - theta^2) / (1 + theta^2),
    i.e. sweep = 2 atan(theta).
    """
    theta = 2 * math.pi * radius / pitch
    return radius * math.sqrt(1 + theta * theta) / theta, 2 * math.atan(theta)


def test_problem_reference_values(q4):
    motion, st = q4
    turn = motion.turn
    assert round(turn.radii_m[0], 6) == 3.005418
    assert round(turn.radii_m[1], 6) == 1.502709
    assert round(turn.length_m, 6) == 13.621245
    np.testing.assert_allclose(np.round(st.xy_m[0, 0], 6), [7.778034, 3.717164], atol=0)
    assert st.times_s[0] == -100.0 and st.times_s[-1] == 100.0 and st.u.shape == (224, 201)


@pytest.mark.parametrize("ratio", [0.5, 1.0, 1.5, 2.0, 3.0, 7.0])
def test_length_is_the_same_for_every_ratio(ratio):
    turn = build_turn(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, ratio)
    assert round(turn.length_m, 6) == 13.621245
    assert turn.radii_m[0] == pytest.approx(ratio * turn.radii_m[1], rel=1e-14)
    total, sweep = closed_form(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m)
    assert turn.radii_sum_m == pytest.approx(total, rel=1e-13)
    assert turn.swept_rad[0] == pytest.approx(sweep, rel=1e-13)
    assert turn.swept_rad[1] == pytest.approx(sweep, rel=1e-13)


def test_lengths_by_ratio_and_the_shortening_answer():
    lengths = lengths_by_ratio(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, np.geomspace(0.05, 20, 30))
    assert np.ptp(lengths) <= 1e-12
    summary = build_turn(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, SCENARIO.radius_ratio).summary()
    assert summary["can_shorten"] is False
    assert "same for every radius ratio" in summary["reason"]
    assert round(summary["turn_length_m"], 6) == 13.621245
    assert [round(r, 6) for r in summary["arc_radii_m"]] == [3.005418, 1.502709]
    assert len(summary["arc_centres_m"]) == 2 and len(summary["tangent_point_m"]) == 2


def test_other_parameters_move_the_turn():
    turn = build_turn(1.5, 5.0, 2.0)
    total, sweep = closed_form(1.5, 5.0)
    assert turn.length_m == pytest.approx(total * sweep, rel=1e-13)
    assert abs(turn.length_m - 13.621245) > 0.1
    with pytest.raises(TurnError):
        build_turn(1.7, 4.5, 0.0)


def test_arcs_are_tangent_where_they_meet_the_spirals_and_each_other():
    turn = build_turn(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, SCENARIO.radius_ratio)
    (c1, c2), (r1, r2) = np.array(turn.centres_m), turn.radii_m
    a, b, t = np.array(turn.entry_xy_m), np.array(turn.exit_xy_m), np.array(turn.tangent_point_m)
    assert np.hypot(*a) == pytest.approx(SCENARIO.turn_radius_m, rel=1e-14)
    assert np.hypot(*b) == pytest.approx(SCENARIO.turn_radius_m, rel=1e-14)
    np.testing.assert_allclose(a, -b, atol=1e-14)
    assert np.linalg.norm(a - c1) == pytest.approx(r1, rel=1e-13)
    assert np.linalg.norm(b - c2) == pytest.approx(r2, rel=1e-13)
    assert np.linalg.norm(t - c1) == pytest.approx(r1, rel=1e-13)
    assert np.linalg.norm(t - c2) == pytest.approx(r2, rel=1e-13)
    assert np.linalg.norm(c2 - c1) == pytest.approx(r1 + r2, rel=1e-13)
    assert turn.turns[0] == -turn.turns[1]  # S-shaped


def test_position_and_tangent_are_continuous_at_the_three_joints():
    turn = build_turn(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, SCENARIO.radius_ratio)
    path = turn_path(turn)
    joints = path.joint_u
    assert len(joints) == 3
    before = np.nextafter(joints, -np.inf)
    assert np.all(path.piece_index(before) == [0, 1, 2]) and np.all(path.piece_index(joints) == [1, 2, 3])
    np.testing.assert_allclose(path.point_at(before), path.point_at(joints), atol=1e-12)
    tan = path.velocity_at(joints) / np.linalg.norm(path.velocity_at(joints), axis=-1, keepdims=True)
    tan_before = path.velocity_at(before) / np.linalg.norm(path.velocity_at(before), axis=-1, keepdims=True)
    np.testing.assert_allclose(tan_before, tan, atol=1e-12)
    np.testing.assert_allclose(path.point_at(joints), [turn.entry_xy_m, turn.tangent_point_m, turn.exit_xy_m],
                               atol=1e-12)
    np.testing.assert_allclose(path.arclength(joints), [0.0, turn.arc_lengths_m[0], turn.length_m], atol=1e-12)
    # Every piece is walked at unit speed in u at the joints (the spirals' u is scaled to match the arcs).
    np.testing.assert_allclose(np.linalg.norm(path.velocity_at(np.concatenate((before, joints))), axis=-1),
                               1.0, atol=1e-12)


def test_arc_length_and_parameter_round_trip():
    path = turn_path(build_turn(SCENARIO.turn_pitch_m, SCENARIO.turn_radius_m, SCENARIO.radius_ratio))
    s = np.linspace(-480.0, 110.0, 2001)
    np.testing.assert_allclose(path.arclength(path.param(s)), s, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(path.tangent(s), axis=-1), 1.0, atol=1e-14)
    h = 1e-5
    fd = np.linalg.norm(path.point(s + h) - path.point(s - h), axis=-1) / (2 * h)
    np.testing.assert_allclose(fd, 1.0, atol=1e-6)  # s is arc length


def on_curve_error(motion: TurnMotion, xy: np.ndarray, u: np.ndarray) -> float:
    """Largest distance-like error (m) of points from the curve of the piece that holds them."""
    turn, b = motion.turn, motion.turn.pitch_m / (2 * math.pi)
    piece = motion.piece_of(u)
    err = np.zeros(u.shape)
    for k, rotation in ((0, 0.0), (3, math.pi)):
        m = piece == k
        x, y = xy[m, 0], xy[m, 1]
        r, phi = np.hypot(x, y), np.arctan2(y, x) - rotation
        turns = np.round((r / b - phi) / (2 * math.pi))
        err[m] = np.abs(r - b * (phi + 2 * math.pi * turns))
        assert np.all(r >= turn.radius_m - 1e-9)  # the spirals are outside the turn-around disc
    for k in (1, 2):
        m = piece == k
        err[m] = np.abs(np.linalg.norm(xy[m] - np.array(turn.centres_m[k - 1]), axis=-1) - turn.radii_m[k - 1])
        assert np.all(np.hypot(xy[m, 0], xy[m, 1]) <= turn.radius_m + 1e-9)  # the arcs are inside it
    return float(err.max())


def test_every_handle_is_on_its_piece_of_the_path(q4):
    motion, st = q4
    assert on_curve_error(motion, st.xy_m, st.u) <= 1e-9
    assert set(np.unique(motion.piece_of(st.u))) == {0, 1, 2, 3}


def test_every_bench_keeps_the_models_handle_distance(q4, geometry):
    motion, st = q4
    chords = np.linalg.norm(st.xy_m[:-1] - st.xy_m[1:], axis=-1)
    assert np.max(np.abs(chords - geometry.handle_distance_m[:, None])) <= 1e-9
    assert np.all(np.diff(st.u, axis=0) < 0)
    assert np.all(chain.nearest_behind(motion.path, st.u, geometry.handle_distance_m, samples=8))


def test_head_walks_at_the_scenario_speed(q4):
    motion, st = q4
    np.testing.assert_allclose(st.speed_mps[0], SCENARIO.head_speed_mps)
    np.testing.assert_allclose(motion.path.arclength(st.u[0]), st.times_s * SCENARIO.head_speed_mps, atol=1e-9)


def test_rigid_bench_speeds_equal_finite_differences_away_from_joints(q4):
    motion, _ = q4
    h = 1e-4
    t = np.array([-100.0, -61.3, -3.7, 0.4, 6.1, 11.9, 17.3, 42.5, 77.7, 100.0])
    now, ahead, behind = motion.states(t), motion.states(t + h), motion.states(t - h)
    fd = np.linalg.norm(ahead.xy_m - behind.xy_m, axis=-1) / (2 * h)
    # Away from joints: no handle within a few steps (along the path) of a joint over [t - h, t + h].
    s = motion.path.arclength(now.u)
    clear = np.min(np.abs(s[..., None] - motion.path.joint_s), axis=-1) > 10 * h * 2.0
    assert clear.mean() > 0.95
    np.testing.assert_allclose(now.speed_mps[clear], fd[clear], atol=1e-6)


def test_fast_chain_matches_the_safe_solver_on_the_turn_path(q4, geometry):
    motion, st = q4
    ref = chain.place_handles_reference(motion.path, st.u[0], geometry.handle_distance_m)
    assert np.max(np.abs(motion.path.point_at(ref) - st.xy_m)) <= 1e-9
    assert np.max(np.abs(ref - st.u)) <= 1e-9


def test_other_head_speed_scales_time(geometry):
    fast = TurnMotion(geometry, Scenario(head_speed_mps=2.0))
    slow = TurnMotion(geometry, SCENARIO)
    a, b = fast.states(np.array([-20.0, 5.0, 30.0])), slow.states(np.array([-40.0, 10.0, 60.0]))
    np.testing.assert_allclose(a.xy_m, b.xy_m, atol=1e-12)
    np.testing.assert_allclose(a.speed_mps, 2.0 * b.speed_mps, rtol=1e-12)


@pytest.mark.parametrize("column", [112, 200])
def test_chain_matches_an_independent_arc_length_march(q4, geometry, column):
    motion, st = q4
    ref = march.march_chain(motion.path, float(motion.head_s(st.times_s[column])), geometry.handle_distance_m)
    assert np.max(np.abs(ref - st.xy_m[:, column])) <= 1e-9
