"""Inputs at the edges that the flags' parsers used to let through (issue 27, attacks 21, 26, 32): each is now
one line and exit status 2 before any work, or refused by the reader in one line."""

from __future__ import annotations

import pytest

from conftest import DEFAULT_MODEL, one_error_line, run_command


@pytest.mark.parametrize("flag, value", [("--head-length", "1e308"), ("--width", "1e-12"),
                                         ("--body-length", "1e6"), ("--hole-offset", "0.001")])
def test_the_model_command_refuses_sizes_no_bench_has(tmp_path, flag, value):
    one_error_line(run_command("dragon_mj.model", "--benches", "5", flag, value, "--out", "m.xml", cwd=tmp_path),
                   flag)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, words", [
    (["--pitch", "0.5,,0.6"], ["--pitch", "empty value"]),
    (["--pitch", "0.5,"], ["--pitch", "empty value"]),
    (["--questions", "\uff12", "--pitch", "0.5"], ["\uff12"]),          # a full-width 2
    (["--questions", "2,", "--pitch", "0.5"], ["questions"])])
def test_the_sweep_refuses_empty_values_and_other_digits(tmp_path, args, words):
    one_error_line(run_command("dragon_mj.sweep", "--out", "out", *args, cwd=tmp_path), *words)
    assert list(tmp_path.iterdir()) == []


def test_a_body_numbered_in_full_width_digits_is_one_line(tmp_path):
    model = tmp_path / "dragon.xml"
    model.write_text(DEFAULT_MODEL.read_text().replace('name="body_001"', 'name="body_\uff10\uff10\uff11"'))
    proc = run_command("dragon_mj.run", "--model", str(model), "--questions", "1", "--no-figures", "--out", "o",
                       cwd=tmp_path)
    one_error_line(proc, "body_")
    assert "Traceback" not in proc.stderr and not (tmp_path / "o").exists()


def _links_edited(tmp_path, old: str, new: str):
    text = DEFAULT_MODEL.read_text()
    assert old in text
    model = tmp_path / "dragon.xml"
    model.write_text(text.replace(old, new, 1))
    return run_command("dragon_mj.run", "--model", str(model), "--questions", "1", "--no-figures", "--out", "o",
                       cwd=tmp_path)


@pytest.mark.parametrize("old, new, words", [
    ('site2="body_001_front"', 'site2="body_002_front"', ["head", "body_001", "not linked"]),
    ("<equality>", "<equality><connect site1=\"body_003_rear\" site2=\"body_009_front\" />", ["not a bench's"]),
])
def test_links_between_the_wrong_handles_are_refused(tmp_path, old, new, words):
    one_error_line(_links_edited(tmp_path, old, new), *words)


def test_a_model_without_equalities_is_one_line(tmp_path):
    import re
    model = tmp_path / "dragon.xml"
    model.write_text(re.sub(r"<equality>.*?</equality>", "", DEFAULT_MODEL.read_text(), flags=re.S))
    proc = run_command("dragon_mj.run", "--model", str(model), "--questions", "1", "--no-figures", "--out", "o",
                       cwd=tmp_path)
    one_error_line(proc, "not linked")


def test_a_two_bench_dragon_on_the_turn_is_one_line(tmp_path):
    """Two benches have no pair that is not neighbours: no clearance to prove (an AttributeError traceback before)."""
    assert run_command("dragon_mj.model", "--benches", "2", "--out", "two.xml", cwd=tmp_path).returncode == 0
    proc = run_command("dragon_mj.run", "--model", "two.xml", "--questions", "4,5", "--no-figures", "--out", "o",
                       cwd=tmp_path)
    one_error_line(proc, "2 benches", "3 benches or more")
    assert not (tmp_path / "o").exists()
