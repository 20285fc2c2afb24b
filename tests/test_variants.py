"""The choreographer's workflow end to end: model variants and other scenarios through the command line,
every answer checked against an independent computation (the scalar reference chain of the tests, the exact
rectangle test, an arc-length march), not against the code under test."""

from __future__ import annotations

import dataclasses

import json
import math
import subprocess
import sys

import mujoco
import numpy as np
import openpyxl
import pytest

from conftest import DEFAULT_MODEL, REPO
from dragon_mj.model.readback import read_geometry
from dragon_mj.scenario import Scenario
from dragon_mj.kinematics.turn import TurnMotion
from reference import rectangles as rect_reference
from reference import scalar_chain
from reference.march import march_chain

# Rounded cells (6 decimals) against a reference good to 1e-9.
CELL_TOL = 5e-7 + 1e-9


def cli(*args: str, module: str = "dragon_mj.run") -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, "-m", module, *args], cwd=REPO, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr
    return proc


def sheet(path, name) -> np.ndarray:
    rows = list(openpyxl.load_workbook(path, read_only=True)[name].iter_rows(values_only=True))
    return np.array([r[1:] for r in rows[1:]], dtype=float)


@pytest.fixture(scope="module", params=["200 benches of 2.0 m", "pitch 0.6 m at 1.5 m/s"])
def variant(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("variant")
    if request.param.startswith("200"):
        model = tmp / "dragon200.xml"
        cli("--benches", "200", "--body-length", "2.0", "--out", str(model), module="dragon_mj.model")
        scenario = Scenario()
    else:
        model = DEFAULT_MODEL
        scenario = Scenario(pitch_m=0.6, head_speed_mps=1.5)
    out = tmp / "results"
    # (The figures are tested in test_figures.py.)
    cli("--model", str(model), "--out", str(out), "--pitch", str(scenario.pitch_m),
        "--head-speed", str(scenario.head_speed_mps), "--no-figures")
    geometry = read_geometry(mujoco.MjModel.from_xml_path(str(model)))
    return geometry, scenario, out, json.loads((out / "summary.json").read_text())


def reference_points(geometry, scenario: Scenario, t: float, pitch: float | None = None) -> np.ndarray:
    return np.array(scalar_chain.chain_points(pitch or scenario.pitch_m, scenario.start_theta_rad,
                                              scenario.head_speed_mps, t, geometry.handle_distance_m))


def test_all_five_questions_answered(variant):
    geometry, _, out, summary = variant
    assert summary["benches"] == geometry.benches
    assert {"q1", "q2", "q3", "q4", "q5"} <= set(summary)
    for name in ("result1.xlsx", "result2.xlsx", "result4.xlsx"):
        assert (out / name).is_file()


def test_q1_against_the_scalar_chain(variant):
    geometry, scenario, out, _ = variant
    positions = sheet(out / "result1.xlsx", "位置")
    assert positions.shape == (2 * geometry.handles, 301)
    for t in (0, 157, 300):
        ref = reference_points(geometry, scenario, float(t))
        assert np.max(np.abs(positions[0::2, t] - ref[:, 0])) <= CELL_TOL
        assert np.max(np.abs(positions[1::2, t] - ref[:, 1])) <= CELL_TOL


def test_q2_is_a_first_touch_by_the_exact_rectangle_test(variant):
    geometry, scenario, out, summary = variant
    t_end = summary["q2"]["termination_time_s"]
    i, j = summary["q2"]["benches"]
    at_end = reference_points(geometry, scenario, t_end)
    d, pair = rect_reference.min_clearance(geometry, at_end)
    assert abs(d) <= 1e-7 and pair == (i - 1, j - 1)
    snapshot = sheet(out / "result2.xlsx", "Sheet1")
    assert np.max(np.abs(snapshot[:, :2] - at_end)) <= CELL_TOL
    # Shortly before, nothing touches yet.
    for dt in (0.05, 1.0, 10.0):
        assert rect_reference.min_clearance(geometry, reference_points(geometry, scenario, t_end - dt))[0] > 0


def test_q3_touches_at_its_critical_moment_and_not_before_the_circle(variant):
    geometry, scenario, _, summary = variant
    q3 = summary["q3"]
    p, t = q3["min_pitch_m"], q3["critical_time_s"]
    touching = reference_points(geometry, scenario, t, pitch=p)
    d, pair = rect_reference.min_clearance(geometry, touching)
    assert -1e-7 <= d <= 1e-6 and pair == tuple(k - 1 for k in q3["critical_benches"])
    assert math.hypot(*touching[0]) > scenario.turn_radius_m
    # A slightly smaller pitch collides there.
    assert rect_reference.min_clearance(geometry, reference_points(geometry, scenario, t, pitch=p - 1e-5))[0] < 0


def test_q4_against_an_arc_length_march(variant):
    geometry, scenario, out, summary = variant
    motion = TurnMotion(geometry, scenario)
    positions = sheet(out / "result4.xlsx", "位置")
    for column in (0, 100, 150):
        t = scenario.q4_start_s + column
        ref = march_chain(motion.path, scenario.head_speed_mps * t, geometry.handle_distance_m)
        assert np.max(np.abs(positions[0::2, column] - ref[:, 0])) <= CELL_TOL
        assert np.max(np.abs(positions[1::2, column] - ref[:, 1])) <= CELL_TOL
    assert summary["q4"]["can_shorten"] is False


def test_q5_peak_against_finite_differences(variant):
    geometry, scenario, _, summary = variant
    q5 = summary["q5"]
    motion = TurnMotion(geometry, dataclasses.replace(scenario, head_speed_mps=1.0))
    s, h = q5["peak_time_s_at_1_mps"], 1e-5
    ahead = march_chain(motion.path, s + h, geometry.handle_distance_m)
    behind = march_chain(motion.path, s - h, geometry.handle_distance_m)
    fd = np.linalg.norm(ahead - behind, axis=-1) / (2 * h)
    assert abs(fd[q5["peak_handle"]] - q5["peak_speed_ratio"]) <= 1e-6
    assert np.max(fd) <= q5["peak_speed_ratio"] + 1e-6
    assert q5["max_head_speed_mps"] == pytest.approx(scenario.speed_limit_mps / q5["peak_speed_ratio"], rel=1e-12)


@pytest.mark.slow
def test_a_hand_edit_of_one_bench_is_respected_by_every_question(tmp_path):
    text = DEFAULT_MODEL.read_text().replace(
        '<site name="body_100_rear" class="segment_rear" />', '<site name="body_100_rear" class="segment_rear" pos="-0.625 0 0" />')
    model = tmp_path / "edited.xml"
    model.write_text(text)
    out = tmp_path / "results"
    cli("--model", str(model), "--out", str(out), "--no-figures")
    summary = json.loads((out / "summary.json").read_text())
    distances = np.full(223, 1.65)
    distances[0] = 2.86
    distances[100] = 1.45
    scenario = Scenario()
    ref = np.array(scalar_chain.chain_points(scenario.pitch_m, scenario.start_theta_rad, 1.0, 300.0, distances))
    positions = sheet(out / "result1.xlsx", "位置")
    assert np.max(np.abs(positions[0::2, 300] - ref[:, 0])) <= CELL_TOL
    t_end = summary["q2"]["termination_time_s"]
    ref = np.array(scalar_chain.chain_points(scenario.pitch_m, scenario.start_theta_rad, 1.0, t_end, distances))
    assert np.max(np.abs(sheet(out / "result2.xlsx", "Sheet1")[:, :2] - ref)) <= CELL_TOL
    geometry = read_geometry(mujoco.MjModel.from_xml_path(str(model)))
    march = march_chain(TurnMotion(geometry, scenario).path, 0.0, distances)
    assert np.max(np.abs(sheet(out / "result4.xlsx", "位置")[0::2, 100] - march[:, 0])) <= CELL_TOL
    assert summary["q3"]["min_pitch_m"] > 0 and summary["q5"]["max_head_speed_mps"] > 0
