"""Question 2: the termination of the coil-in, against the published answer and independent checks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dragon_mj.questions import tables
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.cli.model import generate
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.proofs import bounds, clearance
from dragon_mj.questions.termination import NoTerminationError, find_termination
from dragon_mj.driver.sim import DragonSim
from reference.scalar_chain import chain_points

PUBLISHED_TIME_S = 412.473838
PUBLISHED_HEAD_XY = (1.209931, 1.942784)


@pytest.fixture(scope="module")
def termination(answers):
    return answers(2).detail


def test_termination_time_pair_and_head(termination):
    assert abs(termination.time_s - PUBLISHED_TIME_S) <= 5e-7
    assert termination.benches == (1, 9)
    assert termination.summary() == {"termination_time_s": termination.time_s, "benches": [1, 9]}
    head = termination.state.xy_m[0, 0]
    assert np.max(np.abs(head - PUBLISHED_HEAD_XY)) <= 5e-7
    assert termination.state.times_s[0] == termination.time_s


def _independent_handles(geometry, scenario: Scenario, time_s: float) -> np.ndarray:
    """Every handle at ``time_s`` from the scalar reference chain, shape (H, 2)."""
    return np.array(chain_points(scenario.pitch_m, scenario.start_theta_rad, scenario.head_speed_mps, time_s,
                                 geometry.handle_distance_m))


def test_every_cell_of_result2(dragon, termination):
    """Positions and speeds of every handle at the termination, against the scalar chain (speeds by central differences)."""
    scenario = Scenario()
    t, dt = termination.time_s, 1e-4
    xy = _independent_handles(dragon.geometry, scenario, t)
    ahead = _independent_handles(dragon.geometry, scenario, t + dt)
    behind = _independent_handles(dragon.geometry, scenario, t - dt)
    speed = np.hypot(*(ahead - behind).T) / (2 * dt)
    table = tables.snapshot_table(termination.state)
    assert table.shape == (dragon.geometry.handles, 3)
    expected = np.column_stack((xy, speed))
    cells = table.to_numpy()
    # Each printed cell is the independent value rounded to 6 decimals, unless that value lies
    # within the independent computation's own error (1e-8) of a rounding boundary.
    near_boundary = np.abs(np.abs(expected * 1e6 - np.floor(expected * 1e6)) - 0.5) < 1e-2
    agree = np.isclose(cells, np.round(expected, 6), rtol=0, atol=1e-12)
    assert np.all(agree | (near_boundary & (np.abs(cells - expected) <= 5e-7 + 1e-8)))
    assert np.count_nonzero(agree) >= cells.size - 2
    # Unrounded, the state agrees far better than the printed digits.
    assert np.max(np.abs(termination.state.xy_m[:, 0] - xy)) < 1e-9
    assert np.max(np.abs(termination.state.speed_mps[:, 0] - speed)) < 1e-7


def test_result2_has_the_template_layout(termination, templates):
    import openpyxl

    sheet = openpyxl.load_workbook(templates / "result2_template.xlsx").active
    rows = list(sheet.iter_rows(values_only=True))
    table = tables.snapshot_table(termination.state)
    assert sheet.title == tables.SNAPSHOT_SHEET
    assert list(rows[0][1:]) == list(table.columns)
    assert [r[0] for r in rows[1:]] == list(table.index)


def test_benches_are_apart_before_and_touch_after(dragon, termination):
    """Dense MuJoCo samples: every pair apart before the termination (the near miss near 409.8 s included),
    the terminating pair overlapping just after it."""
    coil = CoilIn(dragon.geometry, Scenario())
    times = np.concatenate((np.linspace(0.0, 405.0, 406), np.arange(405.0, termination.time_s - 1e-6, 0.01),
                            [termination.time_s - 1e-6]))
    state = coil.states(times)
    poses = dragon.bench_poses(state.xy_m)
    dragon.set_detection_distance(0.05)
    for k in range(times.size):
        dragon.set_pose(poses, k)
        dragon.collide()
        assert dragon.clearance().distance_m > 0, f"benches touch at {times[k]} s"
    after = coil.states(np.array([termination.time_s + 1e-6]))
    dragon.set_handles(after.xy_m[:, 0])
    i, j = (b - 1 for b in termination.benches)
    assert dragon.pair_distance(i, j) < 0


def test_rate_bound_holds_along_the_coil(dragon):
    """The clearance scan's rate bound is at least every close pair's rate of change (finite differences)."""
    coil = CoilIn(dragon.geometry, Scenario())
    times = np.linspace(0.0, 412.0, 60)
    dt = 1e-3
    state = coil.states(np.concatenate((times, times + dt)))
    poses = dragon.bench_poses(state.xy_m, state.velocity_mps)
    rates = bounds.rate_bound(dragon.geometry, state.xy_m, poses, dt)[: times.size]
    dragon.set_detection_distance(0.3)
    worst = 0.0
    for k in range(times.size):
        dragon.set_pose(poses, k)
        dragon.collide()
        found = dragon.contacts()
        dragon.set_pose(poses, k + times.size)
        later = np.array([dragon.pair_distance(int(i), int(j)) for i, j in found.benches])
        observed = np.abs(later - found.distance_m) / dt
        worst = max(worst, float(np.max(observed / rates[k])))
    assert 0.0 < worst < 1.0


def test_narrower_boards_terminate_later(tmp_path, termination):
    narrow = generate(DragonDesign(width_m=0.28), tmp_path / "narrow.xml")
    later = find_termination(DragonSim.from_xml_path(narrow), Scenario())
    assert later.time_s > termination.time_s + 1.0


def test_no_termination_is_said_clearly(tmp_path):
    small = generate(DragonDesign(benches=3), tmp_path / "three.xml")
    with pytest.raises(NoTerminationError, match="spiral centre"):
        find_termination(DragonSim.from_xml_path(small), Scenario(pitch_m=3.0))


def test_termination_follows_the_head_speed(dragon, termination):
    """Twice the speed, the same place: half the time (the motion is the same path)."""
    fast = find_termination(dragon, Scenario(head_speed_mps=2.0))
    assert fast.benches == termination.benches
    assert math.isclose(fast.time_s, termination.time_s / 2.0, abs_tol=1e-8)


def test_rate_bound_varies_slowly_within_a_step(dragon):
    """Between two samples the scan takes the larger bound widened by RATE_ALLOWANCE: check that
    covers the bound anywhere in between, for the longest step, all along the coil."""
    coil = CoilIn(dragon.geometry, Scenario())
    step = clearance.MAX_STEP_S
    starts = np.arange(0.0, 412.0 - step, 7.0)
    inner = np.linspace(0.0, step, 11)
    times = (starts[:, None] + inner[None, :]).ravel()
    state = coil.states(times)
    poses = dragon.bench_poses(state.xy_m, state.velocity_mps)
    rates = bounds.rate_bound(dragon.geometry, state.xy_m, poses, step).reshape(starts.size, inner.size)
    ends = np.maximum(rates[:, 0], rates[:, -1])
    assert np.all(rates.max(axis=1) <= (1.0 + clearance.RATE_ALLOWANCE) * ends)
