"""Question 3 in a second process beside the others (dragon_mj.cli.forked, dragon_mj.cli.run.answer_all): the same
answers as one process, the serial order's errors, and no process left behind however the run ends."""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import sys
import time

import pytest

from dragon_mj.cli import forked, run
from dragon_mj.errors import DragonError
from dragon_mj.scenario import Scenario

pytestmark = pytest.mark.skipif(not forked.available(), reason="needs fork and two cores")


def _gone(pid: int) -> bool:
    """Whether process ``pid`` has ended: it no longer exists, or it is a zombie its new parent has not
    reaped yet."""
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] in ("Z", "X")
    except FileNotFoundError:
        return True


def _fails(message):
    raise DragonError(message)


def _crashes():
    return 1 / 0


def test_a_result_an_error_and_a_bug_come_back_from_the_second_process():
    job = forked.Forked(sum, [1.5, 2.5])
    pid = job._pid
    assert job.result() == 4.0 and _gone(pid)
    with pytest.raises(DragonError, match="^no answer here$"):
        forked.Forked(_fails, "no answer here").result()
    with pytest.raises(forked.ForkedError, match="ZeroDivisionError"):
        forked.Forked(_crashes).result()


def test_cancel_kills_and_reaps_a_child_that_still_computes():
    job = forked.Forked(time.sleep, 60)
    pid = job._pid
    assert not job.ready()
    job.cancel()
    assert _gone(pid)
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, 0)
    job.cancel()                                 # twice: nothing more to do


def test_the_answers_beside_are_the_answers_in_one_process(dragon, answers):
    questions = [2, 3, 4]                       # one before question 3, one after (it collects 3 first if done)
    got, seconds = run.answer_all(dragon, Scenario(), questions, run.start_beside(dragon, Scenario(), questions))
    assert [a.question for a in got] == questions and sorted(seconds) == questions
    for a in got:
        assert a.summary == answers(a.question).summary, a.question      # to the bit
    assert got[1].detail.pitch_m == answers(3).detail.pitch_m


@pytest.mark.parametrize("change, first", [({"turn_diameter_m": 30.0}, 3),      # 3 and 4 fail: 3's error
                                           ({"head_speed_mps": 50.0}, 1),       # 1 fails, 3 is still computing
                                           ({"radius_ratio": 20.0}, 4)])        # only 4 fails
def test_the_error_is_the_first_failing_questions_as_in_one_process(dragon, change, first):
    scenario = dataclasses.replace(Scenario(), **change)
    questions = [1, 3, 4]
    with pytest.raises(run.QuestionFailed) as alone:
        run.answer_all(dragon, scenario, questions)
    beside = run.start_beside(dragon, scenario, questions)
    try:
        with pytest.raises(run.QuestionFailed) as together:
            run.answer_all(dragon, scenario, questions, beside)
    finally:
        beside.cancel()
    assert str(together.value) == str(alone.value) and str(alone.value).startswith(f"question {first}: ")


def test_a_run_killed_outright_takes_its_second_process_with_it(tmp_path):
    # The run's parent is killed by SIGKILL (no cleanup of its own): the second process ends with it (Linux's
    # parent-death signal) instead of computing on, and holds none of the run's pipes.
    proc = subprocess.Popen([sys.executable, "-m", "dragon_mj.run", "--no-figures", "--out", str(tmp_path / "o")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 60
    children = []
    while not children and time.monotonic() < deadline and proc.poll() is None:
        children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()
        time.sleep(0.01)
    assert children, "the run started no second process"
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=10)                 # the pipes end with the parent: the child holds none
    deadline = time.monotonic() + 0.5            # (question 3 alone would take it a second more)
    while not all(_gone(int(c)) for c in children) and time.monotonic() < deadline:
        time.sleep(0.01)
    assert all(_gone(int(c)) for c in children)


def test_the_figures_beside_are_the_figures_in_one_process(dragon, answers, tmp_path):
    from dragon_mj.outputs import report
    from dragon_mj.outputs.figures import figure_names

    made = [answers(q) for q in (2, 4)]          # q2's two figures here, q4's in the second process
    paths = {}
    for beside in (False, True):
        out = tmp_path / str(beside)
        written = report.write_figures_and_report(out, made, dragon, Scenario(), beside=beside)
        paths[beside] = [p.relative_to(out) for p in written]
        assert all(p.is_file() for p in written) and not list(out.rglob("*.tmp*"))
    assert paths[True] == paths[False] and len(paths[True]) == 2 * len(figure_names(made)) + 1
    for p in paths[True]:
        if p.suffix == ".png":                   # (an SVG holds its date and random ids)
            assert (tmp_path / "True" / p).read_bytes() == (tmp_path / "False" / p).read_bytes(), p


def _disk_full(path):
    raise OSError(28, "No space left on device", str(path))


def test_a_file_error_in_the_second_process_is_the_same_error_here():
    with pytest.raises(OSError) as err:
        forked.Forked(_disk_full, "/nowhere/result1.xlsx").result()
    assert (err.value.errno, err.value.strerror, err.value.filename) == (28, "No space left on device",
                                                                         "/nowhere/result1.xlsx")


def test_a_workbook_that_cannot_be_written_beside_the_figures_is_one_line_and_no_set(tmp_path, monkeypatch, capsys):
    def full(path, *args, **kwargs):
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(run, "write_workbook", full)          # the second process is a fork: it has it too
    out = tmp_path / "results"
    assert run.main(["--questions", "1,4", "--out", str(out)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("error: [Errno 28] No space left on device: ") and "result" in err[0]
    assert not out.exists() and os.listdir(tmp_path) == []


def test_one_process_forks_nothing(dragon, tmp_path, monkeypatch, capsys):
    def no_fork(*args, **kwargs):
        raise AssertionError("a second process was started")

    monkeypatch.setattr(forked, "Forked", no_fork)
    assert run.start_beside(dragon, Scenario(), [1, 3, 4], parallel=False) is None
    # (q4's figure and the workbooks would go beside.)
    assert run.main(["--one-process", "--questions", "1,4", "--out", str(tmp_path / "o")]) == 0
    assert sorted(os.listdir(tmp_path / "o" / "figures")) == sorted(
        f"{name}.{ext}" for name in ("q1_coil_in", "q4_turn") for ext in ("png", "svg"))
    assert "Question 4" in capsys.readouterr().out


def test_the_work_is_shared_by_its_estimates():
    from dragon_mj.outputs import report

    items = ["q1_coil_in", "q2_clearance", "q2_termination", "q3_min_pitch", "q4_turn", "q5_speed_ratio", report.PAGE]
    for benches in (223, 2000, 5000):
        here, beside = report.share_work(items, benches)
        assert sorted(here + beside) == sorted(items) and here and beside
    # The page's top views grow with the dragon: at 2,000 benches it is the largest piece, and here.
    assert report.PAGE in report.share_work(items, 2000)[0] and report.share_work([report.PAGE], 223) == (
        [report.PAGE], [])
