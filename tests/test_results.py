"""Result workbooks in the official layout, the Python API and the batch command."""

from __future__ import annotations

import json

import numpy as np
import openpyxl
import pytest

from conftest import DEFAULT_MODEL
from dragon_mj import api
from dragon_mj.cli import run
from dragon_mj.errors import DragonError
from dragon_mj.questions import tables


def _sheet_rows(path, sheet):
    wb = openpyxl.load_workbook(path, read_only=True)
    return [list(r) for r in wb[sheet].iter_rows(values_only=True)]


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    assert run.main(["--questions", "1", "--out", str(out)]) == 0
    return out


def test_result1_has_the_templates_layout(batch, templates):
    for sheet in (tables.POSITION_SHEET, tables.SPEED_SHEET):
        ours = _sheet_rows(batch / "result1.xlsx", sheet)
        theirs = _sheet_rows(templates / "result1_template.xlsx", sheet)
        assert ours[0] == theirs[0]
        assert [r[0] for r in ours] == [r[0] for r in theirs]
        assert all(isinstance(v, (int, float)) for r in ours[1:] for v in r[1:])
        assert len(ours[1]) == len(theirs[1])


def test_result1_values_are_the_solvers_to_six_decimals(batch, answers):
    q1 = answers(1)
    rows = _sheet_rows(batch / "result1.xlsx", tables.POSITION_SHEET)
    values = np.array([r[1:] for r in rows[1:]], dtype=float)
    state = q1.detail
    np.testing.assert_array_equal(values[0::2], np.round(state.xy_m[..., 0], 6) + 0.0)
    np.testing.assert_array_equal(values[1::2], np.round(state.xy_m[..., 1], 6) + 0.0)
    assert values[0, 300] == 4.420274 and values[1, 300] == 2.320429
    speeds = np.array([r[1:] for r in _sheet_rows(batch / "result1.xlsx", tables.SPEED_SHEET)[1:]], dtype=float)
    assert speeds[-1, 0] == 0.999311 and speeds[-1, 300] == 0.996478


def test_summary_json(batch):
    summary = json.loads((batch / "summary.json").read_text())
    assert summary["benches"] == 223
    assert summary["model"] == str(DEFAULT_MODEL.resolve())
    assert summary["q1"] == {"status": "answered", "pitch_m": 0.55, "head_speed_mps": 1.0, "times_s": [0.0, 300.0]}
    assert summary["margin_m"] == 0.0 and "timeline" not in summary      # (the timeline: with question 4 or 5)


def test_api_returns_template_labelled_frames(answers, templates):
    q1 = answers(1)
    pos = q1.tables[tables.POSITION_SHEET]
    theirs = _sheet_rows(templates / "result1_template.xlsx", tables.POSITION_SHEET)
    assert list(pos.index) == [r[0] for r in theirs[1:]]
    assert list(pos.columns) == theirs[0][1:]
    assert pos.loc["龙尾（后）x (m)", "0 s"] == -5.305444


def test_labels_follow_the_bench_count():
    assert tables.handle_names(5) == ["龙头", "第1节龙身", "第2节龙身", "龙尾", "龙尾（后）"]
    assert tables.speed_labels(4)[1] == "第1节龙身  (m/s)"


def test_unknown_question_is_a_one_line_error(tmp_path, capsys):
    assert run.main(["--questions", "1,9", "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("error: unknown question '9'")
    assert not (tmp_path / "r").exists()


def test_result4_has_the_templates_layout(answers, templates, tmp_path):
    from dragon_mj.outputs.xlsx import write_workbook

    q4 = answers(4)
    path = write_workbook(tmp_path / "result4.xlsx", q4.tables)
    for sheet in (tables.POSITION_SHEET, tables.SPEED_SHEET):
        ours = _sheet_rows(path, sheet)
        theirs = _sheet_rows(templates / "result4_template.xlsx", sheet)
        assert ours[0] == theirs[0]
        assert [r[0] for r in ours] == [r[0] for r in theirs]
        assert all(isinstance(v, (int, float)) for r in ours[1:] for v in r[1:])
    positions = _sheet_rows(path, tables.POSITION_SHEET)
    assert positions[1][1] == 7.778034 and positions[2][1] == 3.717164  # head at -100 s, docs/problem.md


def test_a_failed_run_writes_nothing(tmp_path, capsys, monkeypatch):
    # (An input a question has no answer to is an outcome, written: tests/test_outcomes.py. An error that is no
    # outcome still stops the run.)
    def broken(*args):
        raise DragonError("no answer here")

    monkeypatch.setitem(run.api.QUESTIONS, 2, broken)
    out = tmp_path / "r"
    assert run.main(["--one-process", "--questions", "1,2", "--out", str(out)]) == 2
    assert capsys.readouterr().err.splitlines() == ["error: question 2: no answer here"]
    assert not out.exists() or not any(out.iterdir())
