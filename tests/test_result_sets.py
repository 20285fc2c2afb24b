"""Result sets never reach outside their folder: the set's paths come from no file's contents, the lock
follows no link, and a run removes only its own folder's leftovers (issue 27's attacks 1, 2 and 5)."""

from __future__ import annotations

import json
import os
import stat

import pytest

from conftest import one_error_line, run_command
from dragon_mj.outputs.files import MANIFEST, RUN_ID, ResultSetError, publish_set


def _publish(out, *names: str) -> str:
    with publish_set(out) as results:
        for name in names:
            results.write_text(name, f"{name} of {results.run_id}\n")
    return results.run_id


def test_an_edited_run_id_never_becomes_a_path(tmp_path):
    """A manifest whose run id is edited to a path outside: the earlier set goes to previous/ inside the folder,
    and the outside file is untouched."""
    out, victim = tmp_path / "res", tmp_path / "elsewhere"
    victim.mkdir()
    (victim / "summary.json").write_text("theirs\n")
    _publish(out, "summary.json", "result1.xlsx")
    manifest = json.loads((out / MANIFEST).read_text())
    manifest["run_id"] = str(victim)
    (out / MANIFEST).write_text(json.dumps(manifest))
    new_id = _publish(out, "summary.json")                      # does not rewrite result1.xlsx: the set moves
    assert (victim / "summary.json").read_text() == "theirs\n" and os.listdir(victim) == ["summary.json"]
    assert os.listdir(out / "previous") == [f"before-{new_id}"]
    assert (out / "previous" / f"before-{new_id}" / "result1.xlsx").is_file()


def test_the_lock_follows_no_link(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n")
    (tmp_path / ".res.lock").symlink_to(victim)
    with pytest.raises(ResultSetError, match="symbolic link"):
        _publish(tmp_path / "res", "summary.json")
    assert victim.read_text() == "keep me\n" and not (tmp_path / "res").exists()


def test_a_fifo_at_the_lock_is_refused(tmp_path):
    os.mkfifo(tmp_path / ".res.lock")
    with pytest.raises(ResultSetError, match="not a regular file"):
        _publish(tmp_path / "res", "summary.json")


def test_a_run_leaves_a_sibling_folders_staging_alone(tmp_path):
    """``--out r.a`` is writing (its staging folder ``.r.a.<random>.staging``) when ``--out r`` starts."""
    with publish_set(tmp_path / "r.a") as first:
        first.write_text("summary.json", "first\n")
        _publish(tmp_path / "r", "summary.json")
        assert first.staging.is_dir()
        first.write_text("result1.xlsx", "still writing\n")
    assert (tmp_path / "r.a" / "result1.xlsx").read_text() == "still writing\n"


def test_new_run_ids_match_what_a_manifest_must_hold(tmp_path):
    assert RUN_ID.fullmatch(_publish(tmp_path / "res", "summary.json"))


def _special_files(tmp_path):
    """A FIFO, and (as root) a character device node, both inside tmp_path."""
    fifo = tmp_path / "fifo.xml"
    os.mkfifo(fifo)
    made = [fifo]
    if os.geteuid() == 0:
        node = tmp_path / "null.xml"
        os.mknod(node, 0o600 | stat.S_IFCHR, os.makedev(1, 3))      # as /dev/null, but here
        made.append(node)
    return made


def test_the_model_command_never_replaces_a_device_or_fifo(tmp_path):
    for target in _special_files(tmp_path):
        before = os.lstat(target)
        proc = run_command("dragon_mj.model", "--benches", "5", "--out", str(target), "--overwrite", cwd=tmp_path)
        one_error_line(proc, "not a regular file")
        after = os.lstat(target)
        assert (after.st_mode, after.st_ino, after.st_rdev) == (before.st_mode, before.st_ino, before.st_rdev)


def test_render_refuses_a_fifo_named_mp4_before_any_frame(tmp_path):
    fifo = tmp_path / "clip.mp4"
    os.mkfifo(fifo)
    proc = run_command("dragon_mj.render", "--no-progress", "--start", "100", "--end", "100.1", "--fps", "10",
                       "--out", str(fifo), cwd=tmp_path, timeout=60)
    one_error_line(proc, "not a regular file")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and sorted(os.listdir(tmp_path)) == ["clip.mp4"]


def test_previous_keeps_the_newest_sets_only(tmp_path):
    """Each run that does not rewrite the whole set moves the earlier one to previous/: at most PREVIOUS_KEPT stay
    (issue 27, attack 31); a folder of the user's there is left alone."""
    from dragon_mj.outputs.files import PREVIOUS_KEPT

    out = tmp_path / "res"
    _publish(out, "summary.json", "result1.xlsx")
    (out / "previous").mkdir()
    (out / "previous" / "mine").mkdir()
    for k in range(PREVIOUS_KEPT + 2):          # each run writes another file than the last: each moves it
        _publish(out, "result2.xlsx" if k % 2 else "result4.xlsx")
    kept = sorted(e.name for e in (out / "previous").iterdir() if e.name != "mine")
    assert len(kept) == PREVIOUS_KEPT and (out / "previous" / "mine").is_dir()
    assert all(any((out / "previous" / name / f).is_file() for f in ("result2.xlsx", "result4.xlsx", "result1.xlsx"))
               for name in kept)


def test_files_added_while_a_run_writes_are_kept(tmp_path):
    """A user's notes.txt and figures/mine.txt, put into the folder during a run, survive its publishing (issue
    27, attack 4); the next run then refuses the folder, naming them."""
    out = tmp_path / "res"
    _publish(out, "summary.json", "figures/q1.png")
    with publish_set(out) as results:
        results.write_text("summary.json", "new\n")
        (out / "notes.txt").write_text("mine\n")
        (out / "figures" / "mine.txt").write_text("mine too\n")
    assert (out / "notes.txt").read_text() == "mine\n" and (out / "figures" / "mine.txt").read_text() == "mine too\n"
    assert (out / "summary.json").read_text() == "new\n"
    with pytest.raises(ResultSetError, match="notes.txt"):
        _publish(out, "summary.json")
