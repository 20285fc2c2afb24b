"""Design sweeps: axes, the same numbers as the API, resuming, a killed worker, failures as rows, figures.

Cheap on purpose: small dragons (50 benches; question 2's answer depends on
the head's neighbourhood only), question 2 mostly, a LocalCluster of two
worker processes shared by the tests that do not kill one.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
import time

import pandas as pd
import pytest

from dragon_mj import api
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario
from dragon_mj.outputs.sweep.axes import AxisError
from dragon_mj.outputs.sweep.engine import SweepError, run_sweep
from dragon_mj.cli.sweep import main
from dragon_mj.outputs.sweep.axes import configuration, parameters, parse_axes
from dragon_mj.outputs.sweep.engine import MAX_CONFIGURATIONS

distributed = pytest.importorskip("distributed")

BENCHES = 50


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  silence_logs=logging.ERROR) as c:
        yield c


def _reference(design: dict, scenario: dict, question: int) -> dict:
    """One single API call, as ``run`` makes it (its ``status`` left out: the sweep's rows have their own)."""
    answer = api.QUESTIONS[question](api.from_design(DragonDesign(**design)), Scenario(**scenario))
    assert answer.answered, answer.summary
    return {k: v for k, v in answer.summary.items() if k != "status"}


# -- axes -------------------------------------------------------------------------------------------


def test_ranges_are_inclusive_and_decimal():
    (axis,) = parse_axes({"--body-length": "1.8:2.6:0.1"})
    assert axis.values == (1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6)
    (axis,) = parse_axes({"width": "0.35:0.25:-0.05"})
    assert axis.values == (0.35, 0.3, 0.25)
    (axis,) = parse_axes({"--benches": "40:60:10"})
    assert axis.values == (40, 50, 60) and all(isinstance(v, int) for v in axis.values)
    assert parse_axes({"--pitch": [0.5, 0.55]})[0].values == (0.5, 0.55)


@pytest.mark.parametrize("axes, words", [
    ({"--colour": "1,2"}, "unknown axis"),
    ({"--width": "0.3:0.2:0.05"}, "wrong sign"),
    ({"--width": "0.2:0.3:-0.05"}, "wrong sign"),
    ({"--width": "0.2:0.3:0"}, "zero"),
    ({"--width": ""}, "no values"),
    ({"--width": "0.2,abc"}, "not a number"),
    ({"--width": "0.2:0.3"}, "start:stop:step"),
    ({"--benches": "40.5"}, "whole numbers"),
    ({"--pitch": "-0.5,0.5"}, "positive"),
    ({"--pitch": "nan"}, "not a number"),
    ({"--pitch": "١"}, "not a number"),
    ({"--pitch": "0.5,0.5"}, "repeats"),
])
def test_bad_axes_are_named(axes, words):
    with pytest.raises(AxisError, match=words):
        parse_axes(axes)


def test_every_model_and_scenario_flag_is_an_axis():
    flags = set(parameters())
    assert {"--benches", "--head-length", "--body-length", "--tail-length", "--width", "--hole-offset",
            "--pitch", "--head-speed", "--start-turn", "--turn-pitch", "--turn-diameter", "--radius-ratio",
            "--speed-limit"} <= flags


def test_tail_follows_body_unless_given():
    assert configuration({"body_length": 2.0}).design["tail_length_m"] == 2.0
    assert configuration({"body_length": 2.0, "tail_length": 2.4}).design["tail_length_m"] == 2.4
    assert configuration({"pitch": 0.5}).scenario["pitch_m"] == 0.5


def _exit_status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as stop:  # argparse's errors
        return stop.code


@pytest.mark.parametrize("argv, words", [
    (["--width", "0.3:0.2:0.05"], "wrong sign"),
    (["--width", "0.2,x"], "not a number"),
    (["--colour", "1"], "unrecognized arguments"),
    (["--questions", "1"], "not '1'"),
    (["--benches", f"2:{MAX_CONFIGURATIONS + 1}:1", "--pitch", "0.5,0.55"], "--yes"),
])
def test_cli_rejects_bad_axes_in_one_line_before_any_work(tmp_path, capsys, argv, words):
    out = tmp_path / "sweep"
    status = _exit_status(["--out", str(out), *argv])
    err = capsys.readouterr().err
    assert status == 2
    assert err.count("\n") == 1 and err.startswith("error:") and words in err
    assert not out.exists()


# -- results ----------------------------------------------------------------------------------------


def test_two_by_two_sweep_equals_four_api_calls(cluster):
    axes = {"--benches": str(BENCHES), "--width": "0.28,0.32", "--pitch": "0.5,0.55"}
    frame = api.sweep(axes, [2, 5], scheduler=cluster.scheduler_address)
    assert list(frame.columns[:3]) == ["benches", "width", "pitch"]
    assert len(frame) == 4 and (frame["status"] == "ok").all()
    for _, row in frame.iterrows():
        config = configuration({"benches": BENCHES, "width": row["width"], "pitch": row["pitch"]})
        q2, q5 = (_reference(config.design, config.scenario, q) for q in (2, 5))
        assert row["termination_time_s"] == q2["termination_time_s"]  # every digit
        assert row["touching_benches"] == str(q2["benches"])
        assert row["max_head_speed_mps"] == q5["max_head_speed_mps"]
        assert row["peak_handle_label"] == q5["peak_handle_label"]
    # The sweep's axes really change the answer: four different termination times.
    assert frame["termination_time_s"].nunique() == 4


def test_resumed_sweep_computes_only_what_is_missing(cluster, tmp_path):
    axes = {"--benches": str(BENCHES), "--body-length": "2.0,2.4", "--pitch": "0.5,0.55"}
    first = run_sweep(axes, [2], out=tmp_path, scheduler=cluster.scheduler_address, figures=False)
    assert first.computed == 4
    parts = sorted((tmp_path / "parts").glob("*.json"))
    assert len(parts) == 4
    # A sweep killed after two configurations: their parts are there, the others are not.
    for lost in parts[2:]:
        lost.unlink()
    kept = {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in parts[:2]}
    lines = []
    again = run_sweep(axes, [2], out=tmp_path, scheduler=cluster.scheduler_address, figures=False,
                      log=lines.append)
    assert (again.computed, again.reused) == (2, 2)
    assert lines[0] == f"resuming {tmp_path}: 2 of 4 configurations already saved, computing 2"
    assert lines[1].startswith("sweep: 2 configurations to compute, questions 2, on 2 workers")
    assert all((p.read_bytes(), p.stat().st_mtime_ns) == saved for p, saved in kept.items())
    stored = pd.read_parquet(tmp_path / "sweep.parquet")
    answers = [c for c in first.table.columns if c != "seconds"]
    pd.testing.assert_frame_equal(stored[answers], first.table[answers])
    assert pd.read_csv(tmp_path / "sweep.csv")["termination_time_s"].tolist() == \
        first.table["termination_time_s"].tolist()
    # Nothing left: a third run computes nothing.
    assert run_sweep(axes, [2], out=tmp_path, scheduler=cluster.scheduler_address, figures=False).computed == 0


def test_killed_worker_still_yields_every_row(tmp_path):
    axes = {"--benches": str(BENCHES), "--width": "0.28,0.32", "--pitch": "0.5,0.55"}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  silence_logs=logging.CRITICAL) as local, distributed.Client(local) as client:
        pids = client.run(os.getpid)
        outcome = {}
        sweep = threading.Thread(target=lambda: outcome.update(result=run_sweep(
            axes, [2], out=tmp_path, scheduler=local.scheduler_address, figures=False)))
        sweep.start()
        killed = None
        deadline = time.monotonic() + 60
        while killed is None and sweep.is_alive() and time.monotonic() < deadline:
            busy = [w for w, keys in client.processing().items() if keys and w in pids]
            if busy:
                killed = pids[busy[0]]
                os.kill(killed, signal.SIGKILL)
            time.sleep(0.02)
        sweep.join(120)
    assert killed is not None, "the sweep ended before a worker could be killed"
    with pytest.raises(ProcessLookupError):
        os.kill(killed, 0)
    frame = outcome["result"].table
    assert len(frame) == 4 and (frame["status"] == "ok").all(), frame["status"].tolist()
    assert not outcome["result"].internal_errors
    for _, row in frame.iterrows():
        config = configuration({"benches": BENCHES, "width": row["width"], "pitch": row["pitch"]})
        assert row["termination_time_s"] == _reference(config.design, config.scenario, 2)["termination_time_s"]


def test_infeasible_configurations_are_rows_with_reasons_and_the_heat_map(tmp_path, capsys):
    """The command on its own LocalCluster: no termination and bad geometry are rows; a PNG heat map."""
    from PIL import Image

    from dragon_mj.outputs.sweep.figures import FIGURE_SIZE_PX, heat_map

    out = tmp_path / "sweep"
    status = main(["--out", str(out), "--workers", "1", "--benches", str(BENCHES), "--width", "0.25",
                   "--body-length", "1.8,2.2", "--hole-offset", "0.275,1.2"])
    captured = capsys.readouterr()
    assert status == 0, captured.err
    assert captured.out.startswith(f"wrote {out / 'sweep.parquet'} and {out / 'sweep.csv'}")
    frame = pd.read_parquet(out / "sweep.parquet").set_index(["body_length", "hole_offset"])
    assert frame.loc[(2.2, 0.275), "status"] == "ok"
    assert "no termination" in frame.loc[(1.8, 0.275), "status"]
    for body in (1.8, 2.2):
        assert "too short for two holes" in frame.loc[(body, 1.2), "status"]
        assert pd.isna(frame.loc[(body, 1.2), "termination_time_s"])

    png = out / "figures" / "heatmap_termination_time_s.png"
    with Image.open(png) as image:
        assert image.format == "PNG" and image.size == FIGURE_SIZE_PX
    axes = parse_axes({"--benches": str(BENCHES), "--width": "0.25", "--body-length": "1.8,2.2",
                       "--hole-offset": "0.275,1.2"})
    fig = heat_map(pd.read_parquet(out / "sweep.parquet"), axes[2], axes[3], 2)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("hole offset (m)", "body length (m)")
    assert [t.get_text() for t in ax.get_xticklabels()] == ["0.275", "1.2"]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["1.8", "2.2"]
    assert fig.axes[1].get_ylabel() == "termination time (s)"  # the colour bar
    no_answer = sorted((p.get_x() + 0.5, p.get_y() + 0.5) for p in ax.patches if p.get_gid() == "no_answer")
    assert no_answer == [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    kinds = [" ".join(t.get_text().split()) for t in ax.get_legend().get_texts()
             if t.get_text().startswith("no answer: ")]          # (wrapped over lines)
    assert len(kinds) == 2, kinds                   # one entry per reason, each with its own hatch
    assert any("no two benches touch" in k for k in kinds) and any("too short for two holes" in k for k in kinds), kinds
    (default,) = [p for p in ax.patches if p.get_gid() == "default"]
    assert (default.get_x() + 0.5, default.get_y() + 0.5) == (0.0, 1.0)  # the cell of hole 0.275, body 2.2


def test_sweep_questions_are_checked():
    """Question 1 is a table per configuration, not a number: a sweep refuses it, as any unknown question."""
    for questions in ("2,1", "2,6"):
        with pytest.raises(SweepError, match=f"not '{questions[-1]}'"):
            run_sweep({"--pitch": "0.5"}, questions)


def test_a_reused_dragon_answers_as_a_fresh_one():
    """A worker keeps its last dragon for the next configuration of the same design: same numbers."""
    from dragon_mj.outputs.sweep import task

    first, second = (configuration({"benches": BENCHES, "pitch": p}) for p in (0.55, 0.5))
    task.answer_configuration(first.design, first.scenario, [2])
    dragon = task._last.dragon[1]
    reused = task.answer_configuration(second.design, second.scenario, [2])
    assert task._last.dragon[1] is dragon  # no new model
    assert reused["answers"][2]["summary"] == _reference(second.design, second.scenario, 2)


def test_one_axis_is_a_line_plot_and_three_axes_one_map_per_value(tmp_path):
    """The figures of a made-up table (no computing): what is drawn for one and for three swept axes."""
    from dragon_mj.outputs.sweep.figures import draw, line_plot

    axes = parse_axes({"--pitch": "0.45,0.5,0.55"})
    frame = pd.DataFrame({"pitch": [0.45, 0.5, 0.55], "termination_time_s": [200.0, None, 412.0],
                          "status": ["ok", "no termination", "ok"]})
    files, note = draw(tmp_path / "one", axes, frame, [2])
    assert [f.name for f in files] == ["line_termination_time_s.png"] and "--pitch" in note
    ax = line_plot(frame, axes[0], 2).axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("pitch (m)", "termination time (s)")
    (no_answer,) = [line for line in ax.lines if line.get_gid() == "no_answer"]
    assert list(no_answer.get_xdata()) == [0.5]

    axes = parse_axes({"--width": "0.25,0.3", "--body-length": "2.0,2.2", "--pitch": "0.5,0.55"})
    rows = [{"width": w, "body_length": b, "pitch": p, "min_pitch_m": w + b + p, "status": "ok"}
            for w in (0.25, 0.3) for b in (2.0, 2.2) for p in (0.5, 0.55)]
    files, note = draw(tmp_path / "three", axes, pd.DataFrame(rows), [3])
    assert sorted(f.name for f in files) == ["heatmap_min_pitch_m_pitch=0.5.png", "heatmap_min_pitch_m_pitch=0.55.png"]
    assert note.startswith("2 heat maps per answer of --width by --body-length, one per value of --pitch")


def test_the_default_configuration_is_the_default_model():
    """With no axis, a configuration is the problem's dragon: the answers of models/bench_dragon.xml.

    The in-memory model and the XML file differ by the XML text's rounding of
    body positions (below 1e-12 m), so the answers agree far inside 1e-6.
    """
    from dragon_mj.outputs.sweep.task import answer_configuration

    config = configuration({})
    swept = answer_configuration(config.design, config.scenario, [2, 5])["answers"]
    dragon = api.load()
    q2, q5 = api.question2(dragon).summary, api.question5(dragon).summary
    assert swept[2]["summary"]["benches"] == q2["benches"]
    assert swept[2]["summary"]["termination_time_s"] == pytest.approx(q2["termination_time_s"], abs=1e-9)
    assert swept[5]["summary"]["max_head_speed_mps"] == pytest.approx(q5["max_head_speed_mps"], abs=1e-9)


@pytest.mark.parametrize("signame, status, words", [("SIGTERM", 143, "terminated (SIGTERM)"),
                                                    ("SIGINT", 130, "interrupted")])
def test_a_signalled_sweep_is_one_line_and_keeps_its_parts(tmp_path, signame, status, words):
    import subprocess
    import sys

    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "dragon_mj.sweep", "--out", str(out), "--pitch", "0.45:0.56:0.002"],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not list((out / "parts").glob("*.json")):          # the cluster is up and has saved a configuration
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.05)
    proc.send_signal(getattr(signal, signame))
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == status, err
    assert err.splitlines()[1:] == [f"{words}: the results so far are in {out / 'parts'}; run the same command "
                                    "again to finish"]
    assert list((out / "parts").glob("*.json")) and not (out / "sweep.parquet").exists()
