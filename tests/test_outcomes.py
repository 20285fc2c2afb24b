"""An outcome for every question (docs/outcomes.md): a question this input gives no answer to has a status
and a reason in summary.json, one sentence printed, no workbook and no figure; the run writes the rest and
exits 0. Exit 2 stays for bad input; a bug still raises."""

from __future__ import annotations

import json

import pytest

from conftest import REPO, run_command
from dragon_mj import api
from dragon_mj.cli import run
from dragon_mj.cli.model import generate
from dragon_mj.kinematics.chain import ChainError
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.model.generate import DragonDesign
from dragon_mj.proofs.certify import ScanError
from dragon_mj.questions.speed import SpeedLimitError
from dragon_mj.scenario import Scenario


def _run(out, *args):
    """``python -m dragon_mj.run --out OUT ARGS``: (the finished process, summary.json as a dict)."""
    proc = run_command("dragon_mj.run", "--out", str(out), *args)
    assert proc.returncode == 0, proc.stderr
    assert "error" not in proc.stderr, proc.stderr
    return proc, json.loads((out / "summary.json").read_text())


def _files(out) -> set[str]:
    """The set's files (its manifest left out)."""
    return {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file() and p.name != ".result-set.json"}


def test_no_contact_is_written_with_the_answers_and_their_figures_only(tmp_path):
    # Benches 0.1 m wide never touch on the 0.55 m spiral: the coil-in has no termination.
    model = generate(DragonDesign(width_m=0.1), tmp_path / "narrow.xml")
    out = tmp_path / "out"
    proc, summary = _run(out, "--model", str(model), "--questions", "1,2")
    centre = CoilIn(api.load(model).geometry, Scenario()).centre_time_s
    q2 = summary["q2"]
    assert q2["status"] == "no_contact" and q2["centre_time_s"] == centre
    assert q2["reason"].startswith("no two benches touch before the head reaches the spiral centre at 442.590256 s")
    assert "termination_time_s" not in q2
    assert summary["q1"]["status"] == "answered" and summary["q1"]["pitch_m"] == 0.55
    assert summary["margin_m"] == 0.0 and "timeline" not in summary
    assert f"Question 2: termination: no_contact\n{q2['reason']}\n" in proc.stdout
    files = _files(out)
    assert {"result1.xlsx", "summary.json", "report.html", "figures/q1_coil_in.png"} <= files
    assert "result2.xlsx" not in files and not any(f.startswith("figures/q2") for f in files)
    assert "no_contact" in (out / "report.html").read_text()


def test_the_head_reaching_the_centre_before_the_end_of_question_1(tmp_path):
    proc, summary = _run(tmp_path / "out", "--no-figures", "--questions", "1", "--pitch", "0.3")
    q1 = summary["q1"]
    assert q1["status"] == "reaches_centre" and q1["centre_time_s"] == pytest.approx(241.412867, abs=1e-6)
    assert "241.412867 s" in q1["reason"] and q1["reason"] in proc.stdout
    assert _files(tmp_path / "out") == {"summary.json"}


def test_benches_colliding_at_the_start(tmp_path):
    proc, summary = _run(tmp_path / "out", "--no-figures", "--questions", "2", "--pitch", "0.3")
    q2 = summary["q2"]
    assert q2["status"] == "colliding_at_start" and "already overlap" in q2["reason"] and "--pitch" in q2["reason"]
    assert _files(tmp_path / "out") == {"summary.json"}


def test_no_minimum_pitch(tmp_path):
    # 0.01 turns out, the head starts inside the turn circle at every pitch.
    proc, summary = _run(tmp_path / "out", "--no-figures", "--questions", "3", "--start-turn", "0.01")
    q3 = summary["q3"]
    assert q3["status"] == "no_minimum_pitch" and "min_pitch_m" not in q3
    assert "inside the turn-around circle" in q3["reason"] and q3["reason"] in proc.stdout


def test_an_infeasible_turn_names_the_benches_and_the_moment_and_question_5_has_no_number(tmp_path):
    # 40 benches on a 1.0 m turn pitch: the head, on the S-curve, runs into the strand coiling in beside it.
    model = generate(DragonDesign(benches=40), tmp_path / "short.xml")
    out = tmp_path / "out"
    proc, summary = _run(out, "--model", str(model), "--questions", "1,4,5", "--turn-pitch", "1.0",
                         "--head-speed", "0.5")
    at_unit_speed = api.question4(api.load(model), Scenario(turn_pitch_m=1.0)).summary
    for q in ("q4", "q5"):
        found = summary[q]
        assert found["status"] == "infeasible" and found["kind"] == "contact"
        assert found["bench"] == 1 and found["other_bench"] == at_unit_speed["other_bench"] > 3
        assert found["time_s"] == pytest.approx(2 * at_unit_speed["time_s"], abs=2e-6)
        assert found["reason"].startswith("the turn-around is infeasible: bench 1 (the head) touches bench ")
        assert f"{found['time_s']:.6f} s into the turn" in found["reason"]
    assert summary["q4"]["reason"] == summary["q5"]["reason"]
    assert "max_head_speed_mps" not in summary["q5"] and "turn_length_m" not in summary["q4"]
    assert summary["q1"]["status"] == "answered" and "timeline" not in summary
    assert "Question 5: speed limit: infeasible\nthe turn-around is infeasible: " in proc.stdout
    files = _files(out)
    assert "result1.xlsx" in files and "result4.xlsx" not in files
    assert not any(f.startswith(("figures/q4", "figures/q5")) for f in files)


def test_an_unresolved_proof_is_an_outcome(tmp_path, monkeypatch, capsys):
    def unsettled(*args, **kwargs):
        raise ScanError("the pair level did not finish")

    monkeypatch.setattr(api, "find_termination", unsettled)
    out = tmp_path / "out"
    assert run.main(["--one-process", "--no-figures", "--questions", "1,2", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["q2"] == {"status": "unresolved", "reason": "the pair level did not finish"}
    assert _files(out) == {"summary.json", "result1.xlsx"}
    assert "Question 2: termination: unresolved\nthe pair level did not finish" in capsys.readouterr().out


def test_an_unproved_speed_limit_is_unresolved_on_a_feasible_turn(monkeypatch):
    def unproved(*args, **kwargs):
        raise SpeedLimitError("the peak speed ratio could not be proved: the bound does not close")

    monkeypatch.setattr(api, "find_speed_limit", unproved)
    answer = api.question5(api.from_design(DragonDesign(benches=40)))
    assert answer.status == "unresolved" and not answer.answered and answer.workbook is None
    assert answer.summary["reason"].startswith("the peak speed ratio could not be proved")
    assert api.figures(None, [answer]) == {}


def test_a_bug_and_an_error_that_is_no_outcome_still_raise(monkeypatch):
    dragon = api.from_design(DragonDesign(benches=10))
    for error in (ZeroDivisionError("a bug"), ChainError("no handle position behind")):
        def broken(*args, error=error):
            raise error

        monkeypatch.setattr(api, "find_termination", broken)
        with pytest.raises(type(error)):
            api.question2(dragon)


def test_bad_input_is_still_exit_2_and_nothing_written(tmp_path):
    proc = run_command("dragon_mj.run", "--out", str(tmp_path / "out"), "--questions", "2", "--pitch", "-1")
    assert proc.returncode == 2 and proc.stderr.startswith("error: ") and "--pitch" in proc.stderr
    assert not (tmp_path / "out").exists()


def test_the_outcomes_are_the_documented_ones():
    text = (REPO / "docs" / "outcomes.md").read_text()
    for status, (questions, _) in api.OUTCOMES.items():
        assert f"| `{status}` |" in text, status
    assert api.ANSWERED == "answered"
