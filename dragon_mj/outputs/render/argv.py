"""The command line of ``python -m dragon_mj.render`` written for a :class:`ClipSpec`, and its exit status when
this machine cannot render: what the batch command's subprocess clips need (the parser is in :mod:`dragon_mj.cli.render`)."""

from __future__ import annotations

from pathlib import Path

from dragon_mj.outputs.render.spec import ClipSpec
from dragon_mj.scenario import Scenario, flag_fields

EXIT_CANNOT_RENDER = 1
# Scenario flags that change nothing in a picture (question 5's speed limit), not offered by the render commands.
UNUSED_SCENARIO_FLAGS = ("--speed-limit",)


def render_scenario_argv(scenario: Scenario) -> list[str]:
    """The scenario flags of the render commands (all but UNUSED_SCENARIO_FLAGS) that reproduce ``scenario``."""
    argv = []
    for field in flag_fields():
        if field.metadata["flag"] not in UNUSED_SCENARIO_FLAGS:
            argv += [field.metadata["flag"], repr(getattr(scenario, field.name))]
    return argv


def clip_argv(spec: ClipSpec, model_path: Path | None, scenario: Scenario) -> list[str]:
    """The command-line flags that ask for ``spec`` on ``model_path`` with ``scenario``."""
    argv = ["--scene", spec.scene, "--camera", spec.camera, "--fps", repr(spec.fps), "--speedup",
            repr(spec.speedup), "--width", str(spec.width), "--height", str(spec.height),
            "--out", str(spec.out_path())]
    if spec.hold_s is not None:
        argv += ["--hold", repr(spec.hold_s)]
    if model_path is not None:
        argv += ["--model", str(model_path)]
    for flag, value in (("--start", spec.start_s), ("--end", spec.end_s)):
        if value is not None:
            argv += [flag, repr(value)]
    return argv + render_scenario_argv(scenario)
