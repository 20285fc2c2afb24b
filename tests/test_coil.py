"""Question 1: the coil-in kinematics, against the reference values of docs/problem.md, a scalar reference and properties."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from reference import scalar_chain
from dragon_mj.kinematics import chain
from dragon_mj.cli.model import generate
from dragon_mj.model import generate as gen
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.model.readback import read_geometry
from dragon_mj.scenario import Scenario

SCENARIO = Scenario()


@pytest.fixture(scope="module")
def q1(dragon):
    motion = CoilIn(dragon.geometry, SCENARIO)
    return motion, motion.states(SCENARIO.q1_times_s())


def test_problem_reference_values(q1):
    _, st = q1
    np.testing.assert_allclose(np.round(st.xy_m[0, 300], 6), [4.420274, 2.320429], atol=0)
    np.testing.assert_allclose(np.round(st.xy_m[-1, 0], 6), [-5.305444, -10.676584], atol=0)
    assert round(st.speed_mps[-1, 0], 6) == 0.999311
    assert round(st.speed_mps[-1, 300], 6) == 0.996478
    np.testing.assert_allclose(st.xy_m[0, 0], [8.8, 0.0], atol=1e-12)
    np.testing.assert_allclose(st.xy_m[0, 60], [5.80, -5.77], atol=0.01)


def test_every_handle_is_on_the_spiral(q1):
    _, st = q1
    b = SCENARIO.pitch_m / (2 * math.pi)
    x, y = st.xy_m[..., 0], st.xy_m[..., 1]
    r, phi = np.hypot(x, y), np.arctan2(y, x)
    turns = np.round((r / b - phi) / (2 * np.pi))
    assert np.max(np.abs(r - b * (phi + 2 * np.pi * turns))) <= 1e-9


def test_every_bench_keeps_the_models_handle_distance(q1, dragon):
    _, st = q1
    chords = np.linalg.norm(st.xy_m[:-1] - st.xy_m[1:], axis=-1)
    assert np.max(np.abs(chords - dragon.geometry.handle_distance_m[:, None])) <= 1e-9


def test_each_handle_is_behind_the_one_ahead(q1):
    _, st = q1
    assert np.all(np.diff(st.u, axis=0) < 0)


def test_head_speed_is_the_one_asked(q1):
    motion, st = q1
    np.testing.assert_allclose(st.speed_mps[0], SCENARIO.head_speed_mps)
    h = 1e-4
    t = np.array([10.0, 150.0, 299.0])
    ahead, behind = motion.states(t + h), motion.states(t - h)
    fd = np.linalg.norm(ahead.xy_m[0] - behind.xy_m[0], axis=-1) / (2 * h)
    np.testing.assert_allclose(fd, SCENARIO.head_speed_mps, atol=1e-6)


def test_rigid_bench_speeds_equal_finite_differences(q1):
    motion, _ = q1
    h = 1e-4
    t = np.array([0.5, 77.0, 201.3, 300.0])
    now, ahead, behind = motion.states(t), motion.states(t + h), motion.states(t - h)
    fd = np.linalg.norm(ahead.xy_m - behind.xy_m, axis=-1) / (2 * h)
    np.testing.assert_allclose(now.speed_mps, fd, atol=1e-6)


def test_vectorized_chain_matches_the_scalar_reference(q1, dragon):
    _, st = q1
    for t in (0, 300):
        ref = np.array(scalar_chain.chain_points(SCENARIO.pitch_m, SCENARIO.start_theta_rad, 1.0, float(t),
                                                 dragon.geometry.handle_distance_m))
        assert np.max(np.abs(st.xy_m[:, t] - ref)) <= 1e-9


def test_fast_path_matches_the_safe_solver(q1, dragon):
    motion, st = q1
    ref = chain.place_handles_reference(motion.path, st.u[0], dragon.geometry.handle_distance_m)
    assert np.max(np.abs(motion.path.point_at(ref) - st.xy_m)) <= 1e-9


def test_other_bench_sizes_move_the_handles(tmp_path, q1):
    _, default = q1
    path = generate(gen.DragonDesign(body_length_m=2.0), tmp_path / "short.xml")
    geometry = read_geometry(mujoco.MjModel.from_xml_path(str(path)))
    st = CoilIn(geometry, SCENARIO).states(np.array([0.0, 300.0]))
    chords = np.linalg.norm(st.xy_m[:-1] - st.xy_m[1:], axis=-1)
    np.testing.assert_allclose(chords[1:-1], 1.45, atol=1e-9)
    np.testing.assert_allclose(st.xy_m[:2], default.xy_m[:2, [0, 300]], atol=1e-12)  # the head bench is unchanged
    assert np.linalg.norm(st.xy_m[-1, 0] - default.xy_m[-1, 0]) > 1.0
    ref = np.array(scalar_chain.chain_points(SCENARIO.pitch_m, SCENARIO.start_theta_rad, 1.0, 300.0,
                                             geometry.handle_distance_m))
    assert np.max(np.abs(st.xy_m[:, 1] - ref)) <= 1e-9


def test_the_centre_is_a_clear_error(dragon):
    motion = CoilIn(dragon.geometry, SCENARIO)
    with pytest.raises(chain.ChainError, match="centre"):
        motion.states(np.array([motion.centre_time_s + 1.0]))
