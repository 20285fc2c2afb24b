"""A sweep's folder holds only what a sweep wrote (issue 27, attacks 6 and 30): a user's own files there are
refused before any work, an empty --out is refused, and a new grid's figures replace an earlier grid's."""

from __future__ import annotations

import pytest

from conftest import one_error_line, run_command
from dragon_mj.outputs.sweep.engine import run_sweep
from dragon_mj.outputs.sweep.folder import RECORD, SweepFolderError, check_folder, record


def _sweep_files(out, names):
    written = []
    for name in names:
        path = out / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"{name}\n")
        written.append(path)
    return written


@pytest.mark.parametrize("theirs", ["sweep.csv", "figures/mine.png", "notes.txt"])
def test_a_users_file_is_refused_before_any_work(tmp_path, theirs):
    out = tmp_path / "sweep"
    _sweep_files(out, [theirs])
    with pytest.raises(SweepFolderError, match=theirs.split("/")[-1]):
        run_sweep({"--pitch": "0.5"}, [2], out=out)          # refused before a cluster starts
    assert (out / theirs).read_text() == f"{theirs}\n"


def test_a_file_the_sweep_wrote_then_edited_is_the_users(tmp_path):
    out = tmp_path / "sweep"
    record(out, _sweep_files(out, ["sweep.csv", "figures/heatmap_a.png"]))
    check_folder(out)                                          # the sweep's own files: accepted
    (out / "sweep.csv").write_text("edited by hand\n")
    with pytest.raises(SweepFolderError, match="sweep.csv"):
        check_folder(out)


def test_a_new_grid_replaces_the_earlier_grids_figures(tmp_path):
    out = tmp_path / "sweep"
    record(out, _sweep_files(out, ["sweep.csv", "figures/heatmap_a.png", "figures/heatmap_b.png"]))
    (out / "parts").mkdir()
    (out / "parts" / "x.json").write_text("{}")
    record(out, _sweep_files(out, ["sweep.csv", "figures/line_a.png"]))
    assert sorted(p.name for p in (out / "figures").iterdir()) == ["line_a.png"]
    assert (out / "parts" / "x.json").is_file() and (out / RECORD).is_file()
    check_folder(out)


def test_an_empty_out_is_refused(tmp_path):
    one_error_line(run_command("dragon_mj.sweep", "--out", "", "--pitch", "0.5", cwd=tmp_path), "--out")
    assert list(tmp_path.iterdir()) == []
