"""Shared fixtures: the default model, the templates beside the checkout, a scalar reference chain."""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import pytest

REPO = Path(__file__).resolve().parents[1]
DEFAULT_MODEL = REPO / "models" / "bench_dragon.xml"
# The official templates are not part of the repository: ../shared/templates beside the checkout, or
# $DRAGON_MJ_TEMPLATES. docs/problem.md describes their layout.
TEMPLATES = Path(os.environ.get("DRAGON_MJ_TEMPLATES", REPO.parent / "shared" / "templates"))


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
