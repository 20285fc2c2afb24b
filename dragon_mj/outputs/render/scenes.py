"""The scenes' motion: the coil-in (questions 1-2) with its first contact, and the turn-around (question 4).

MuJoCo must not be imported before the GL backend is chosen, so the driver and
the termination search (which import it) are imported inside the functions here;
the motions (numpy only) are not.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from dragon_mj.errors import DragonError
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.scenario import Scenario
from dragon_mj.outputs.render.errors import RenderError

if TYPE_CHECKING:
    from dragon_mj.questions.termination import Termination

SCENES = ("coil", "turn")
# A frame this close before the first contact (s) counts as showing it (frame times carry rounding).
CONTACT_TIME_TOLERANCE_S = 1e-9


def shows_contact(time_s: float, termination: Termination | None) -> bool:
    """Whether a frame at ``time_s`` (s) is at or after the first contact (so the touching pair is marked)."""
    return termination is not None and time_s >= termination.time_s - CONTACT_TIME_TOLERANCE_S


def scene_motion(scene: str, geometry, scenario: Scenario):
    """The motion of ``scene``: an object with ``states(times_s) -> ChainState`` and ``.path``."""
    if scene == "coil":
        return CoilIn(geometry, scenario)
    try:
        with np.errstate(over="raise", divide="raise", invalid="raise"):  # an error here, not a warning and a NaN
            return TurnMotion(geometry, scenario)
    except (ArithmeticError, ValueError) as err:  # DragonErrors pass: they say what is wrong
        if isinstance(err, DragonError):
            raise
        raise RenderError(f"no turn-around for --turn-pitch {scenario.turn_pitch_m:g} m and --turn-diameter "
                          f"{scenario.turn_diameter_m:g} m ({type(err).__name__}: {err}); use values nearer the "
                          f"problem's {Scenario.turn_pitch_m:g} m and {Scenario.turn_diameter_m:g} m") from None


def find_first_contact(model_path: Path, scenario: Scenario) -> Termination | None:
    """The coil-in's termination (question 2): its time (s) and 1-based bench pair, or None when there is none.

    Runs :func:`dragon_mj.questions.termination.find_termination` on the bare
    dragon model (not the staged one), as the search expects; its
    ``NoTerminationError`` (the head reaches the centre first) gives None.
    """
    from dragon_mj.questions.termination import NoTerminationError, find_termination
    from dragon_mj.driver.sim import DragonSim

    try:
        return find_termination(DragonSim.from_xml_path(model_path), scenario)
    except NoTerminationError:
        return None


def default_start(scene: str, scenario: Scenario) -> float:
    """The scene's default first frame time (s): coil 0 s, turn the start of the question-4 range."""
    return 0.0 if scene == "coil" else scenario.q4_start_s


def default_end(scene: str, scenario: Scenario, termination: Termination | None) -> float:
    """The scene's default end (s): coil the termination time, turn the end of the question-4 range.

    Raises:
      RenderError: the coil's default end when the coil-in has no termination.
    """
    if scene == "turn":
        return scenario.q4_end_s
    if termination is None:
        raise RenderError("the coil clip ends at the termination time by default, and no two benches touch "
                          "before the head reaches the spiral centre; pass --end S")
    return termination.time_s
