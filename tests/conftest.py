"""Shared fixtures (the default model, the templates beside the checkout, the default answers) and the one way
the tests run a command: :func:`run_command`, with :func:`one_error_line` for a command that must fail in one line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import mujoco
import pytest

REPO = Path(__file__).resolve().parents[1]
DEFAULT_MODEL = REPO / "models" / "bench_dragon.xml"
# The official templates are not part of the repository: ../shared/templates beside the checkout, or
# $DRAGON_MJ_TEMPLATES. docs/problem.md describes their layout.
TEMPLATES = Path(os.environ.get("DRAGON_MJ_TEMPLATES", REPO.parent / "shared" / "templates"))


def run_command(module: str, *args: str, cwd: Path = REPO, timeout: float = 300, **kwargs) -> subprocess.CompletedProcess:
    """``python -m <module> <args>`` as a user runs it, in ``cwd``; its output captured as text."""
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, **kwargs)


def one_error_line(proc: subprocess.CompletedProcess, *words: str, status: int = 2) -> str:
    """The one line a failed command prints: exit ``status``, stderr exactly one line ``error: ...`` holding every
    word (so no traceback, no second line); the line."""
    assert proc.returncode == status, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    for word in words:
        assert word in lines[0], lines[0]
    return lines[0]


@pytest.fixture(scope="session")
def default_model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(DEFAULT_MODEL))


@pytest.fixture(scope="session")
def dragon():
    from dragon_mj.driver.sim import DragonSim
    return DragonSim.from_xml_path(DEFAULT_MODEL)


@pytest.fixture(scope="session")
def geometry(default_model):
    from dragon_mj.model.readback import read_geometry
    return read_geometry(default_model)


@pytest.fixture(scope="session")
def templates() -> Path:
    if not TEMPLATES.is_dir():
        pytest.skip(f"the official templates are absent ({TEMPLATES} does not exist; set DRAGON_MJ_TEMPLATES "
                    "to the folder holding result1_template.xlsx): the template comparison is not run")
    return TEMPLATES


@pytest.fixture(scope="session")
def answers(dragon):
    """The default dragon's answers with the default scenario (``api.Answer`` by question), each computed once."""
    from dragon_mj import api
    from dragon_mj.scenario import Scenario

    cache = {}

    def answer(question: int):
        if question not in cache:
            cache[question] = api.QUESTIONS[question](dragon, Scenario())
        return cache[question]

    return answer


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist (``--dist loadgroup``), keep each module that builds module-scoped fixtures on one
    worker, so its dragons and runs are built once, not once per worker; other tests go wherever is free."""
    for item in items:
        module = item.module
        if any(getattr(f, "_fixture_function_marker", None) is not None and f._fixture_function_marker.scope == "module"
               for f in vars(module).values()):
            item.add_marker(pytest.mark.xdist_group(module.__name__))
