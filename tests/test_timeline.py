"""The show's timeline (dragon_mj.kinematics.timeline, docs/kinematics/timeline.md) against independent
computations: the spiral's arc length by quadrature, the turn's length, the tail's exit by a scan of the chain."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from conftest import run_command
from dragon_mj import api
from dragon_mj.kinematics import chain
from dragon_mj.kinematics.timeline import show_timeline
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.kinematics.turn_window import unit_speed_motion
from dragon_mj.scenario import Scenario

TURN_LENGTH_M = 13.621245      # docs/problem.md


@pytest.fixture(scope="module")
def unit(geometry):
    return show_timeline(geometry, Scenario())


def test_the_coil_in_length_is_the_spirals_arc_by_quadrature(unit):
    scenario = Scenario()
    b = scenario.turn_pitch_m / (2 * np.pi)
    lo, hi, n = scenario.turn_radius_m / b, 2 * np.pi * scenario.start_turn, 2_000_000
    theta = np.linspace(lo, hi, n + 1)
    speed = b * np.sqrt(1 + theta * theta)                   # |d(b theta (cos, sin))/d theta|
    h = (hi - lo) / n
    simpson = h / 3 * (speed[0] + speed[-1] + 4 * speed[1:-1:2].sum() + 2 * speed[2:-1:2].sum())
    assert unit.coil_in_length_m == pytest.approx(simpson, rel=1e-12)
    assert unit.head_at_turn_circle_s == unit.coil_in_length_m
    assert unit.coil_in_length_m == pytest.approx(1330.042542, abs=1e-6)


@pytest.mark.parametrize("speed", [1.0, 2.5])
def test_the_turn_takes_its_length_over_the_head_speed(geometry, unit, speed):
    found = show_timeline(geometry, Scenario(head_speed_mps=speed))
    assert found.turn_length_m == pytest.approx(TURN_LENGTH_M, abs=5e-7)
    assert found.turn_duration_s == pytest.approx(TURN_LENGTH_M / speed, abs=5e-7)
    assert found.head_speed_mps == speed and found.coil_in_length_m == unit.coil_in_length_m
    assert found.head_at_turn_circle_s == pytest.approx(unit.head_at_turn_circle_s / speed, rel=1e-15)
    assert found.head_leaves_turn_s == pytest.approx(found.head_at_turn_circle_s + found.turn_duration_s, rel=1e-15)
    assert found.tail_leaves_after_entry_s == pytest.approx(unit.tail_leaves_after_entry_s / speed, rel=1e-15)
    assert found.tail_leaves_turn_s == pytest.approx(found.head_at_turn_circle_s + found.tail_leaves_after_entry_s,
                                                     rel=1e-15)


@pytest.mark.slow
def test_the_tail_leaves_the_turn_where_a_scan_of_the_chain_sees_it(geometry, unit):
    motion = unit_speed_motion(geometry, Scenario())
    exit_u = float(motion.path.joint_u[-1])
    d = geometry.handle_distance_m

    def tail_u(head_s):
        return chain.place_handles(motion.path, motion.path.param(np.asarray(head_s, dtype=float)), d)[-1]

    # A scan every 1 cm of the head's arc length: the first sample with the tail out.
    s = np.arange(motion.turn.length_m, motion.turn.length_m + 500.0, 0.01)
    out = np.flatnonzero(tail_u(s) >= exit_u)
    assert out.size and out[0] > 0
    first = s[out[0]]
    assert first - 0.01 < unit.tail_leaves_after_entry_s <= first
    # Then, a microsecond either side of the moment: inside, then out; and the tail's rear handle at the exit.
    after = unit.tail_leaves_after_entry_s
    assert tail_u([after - 1e-6])[0] < exit_u <= tail_u([after + 1e-6])[0]
    state = TurnMotion(geometry, Scenario()).states(np.array([after]))
    assert np.hypot(*(state.xy_m[-1, 0] - np.asarray(motion.turn.exit_xy_m))) < 1e-9


def test_a_slower_head_leaves_the_same_place_later(geometry):
    slow = show_timeline(geometry, Scenario(head_speed_mps=0.25))
    motion = unit_speed_motion(geometry, Scenario())
    state = TurnMotion(geometry, Scenario(head_speed_mps=0.25)).states(np.array([slow.tail_leaves_after_entry_s]))
    assert np.hypot(*(state.xy_m[-1, 0] - np.asarray(motion.turn.exit_xy_m))) < 1e-9


def test_the_run_prints_and_writes_the_timeline_at_the_chosen_speed(tmp_path, geometry):
    proc = run_command("dragon_mj.run", "--no-figures", "--questions", "4", "--head-speed", "2",
                       "--out", str(tmp_path / "out"))
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    expected = show_timeline(geometry, Scenario(head_speed_mps=2.0))
    assert summary["timeline"] == dataclasses.asdict(expected)
    assert "The show's timeline\n" in proc.stdout
    assert f"reaches the turn circle at {expected.head_at_turn_circle_s:.6f} s" in proc.stdout
    assert f"the tail has left the turn at {expected.tail_leaves_turn_s:.6f} s" in proc.stdout
    assert api.timeline(api.load(), Scenario(head_speed_mps=2.0)) == expected
