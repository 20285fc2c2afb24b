"""The Python API: the five questions as functions that return tables and summaries.

The CLI (:mod:`dragon_mj.run`) is a thin layer over this module; a notebook
user gets the same answers without files::

    from dragon_mj import api
    dragon = api.load()                      # the default model
    q1 = api.question1(dragon)               # Scenario() defaults
    q1.tables["位置"].loc["龙头x (m)", "300 s"]
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

import pandas as pd

from . import tables
from .coil import CoilIn
from .model import default_model_path
from .scenario import Scenario
from .sim import DragonSim

REPORT_TIMES_Q1_S = (0.0, 60.0, 120.0, 180.0, 240.0, 300.0)


@dataclasses.dataclass
class Answer:
    """One question's answer.

    Attributes:
      question: its number, 1..5.
      summary: the values for summary.json (full-precision floats).
      tables: sheet name -> DataFrame, in the template layout (empty when the question has no workbook).
      workbook: file name of the result workbook (``result1.xlsx``), or None.
      report: the printed report: a title and a DataFrame or text lines.
      detail: the raw result object of the computation.
    """

    question: int
    summary: dict
    tables: dict[str, pd.DataFrame]
    workbook: str | None
    report: list
    detail: object = None


def load(model_path: str | Path | None = None) -> DragonSim:
    """Load a dragon model (default: the packaged bench dragon) and read its geometry."""
    return DragonSim.from_xml_path(default_model_path() if model_path is None else model_path)


def question1(dragon: DragonSim, scenario: Scenario = Scenario()) -> Answer:
    """Coiling in: every handle's position and speed at every whole second."""
    scenario.validate()
    motion = CoilIn(dragon.geometry, scenario)
    state = motion.states(scenario.q1_times_s())
    report_times = [t for t in REPORT_TIMES_Q1_S if t <= scenario.q1_end_s]
    return Answer(
        question=1,
        summary={"pitch_m": scenario.pitch_m, "head_speed_mps": scenario.head_speed_mps,
                 "times_s": [float(state.times_s[0]), float(state.times_s[-1])]},
        tables={tables.POSITION_SHEET: tables.position_table(state), tables.SPEED_SHEET: tables.speed_table(state)},
        workbook="result1.xlsx",
        report=[("Question 1: coiling in (positions m, speeds m/s)", tables.report_table(state, report_times))],
        detail=state,
    )


QUESTIONS: dict[int, Callable[[DragonSim, Scenario], Answer]] = {1: question1}
