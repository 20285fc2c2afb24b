"""Shared command-line plumbing: an argument parser whose errors are one line and exit status 2."""

from __future__ import annotations

import argparse
import sys

EXIT_BAD_INPUT = 2


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser that reports a usage error as one line (``error: ...``) and exits with 2."""

    def error(self, message: str):  # noqa: D102 (argparse's signature)
        print(f"error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


# Scenario fields that have a command-line flag: (flag, Scenario field, help text with its unit).
SCENARIO_FLAGS = (
    ("--pitch", "pitch_m", "coil-in spiral pitch, m"),
    ("--head-speed", "head_speed_mps", "speed of the head's front handle, m/s"),
    ("--start-turn", "start_turn", "the head starts on this turn of the spiral, on the +x axis"),
    ("--turn-pitch", "turn_pitch_m", "spiral pitch of the turn-around (questions 4 and 5), m"),
    ("--turn-diameter", "turn_diameter_m", "diameter of the turn-around disc, m"),
    ("--radius-ratio", "radius_ratio", "first turn-around arc's radius over the second's"),
    ("--speed-limit", "speed_limit_mps", "largest allowed handle speed (question 5), m/s"),
)


def add_scenario_flags(parser: argparse.ArgumentParser) -> None:
    """Add one flag per scenario parameter, with the Scenario defaults."""
    from .scenario import Scenario

    defaults = Scenario()
    group = parser.add_argument_group("scenario (defaults: the problem's)")
    for flag, field, text in SCENARIO_FLAGS:
        group.add_argument(flag, dest=field, type=float, default=getattr(defaults, field),
                           metavar=flag[2:].upper().replace("-", "_"), help=f"{text} (%(default)s)")


def scenario_from_args(args: argparse.Namespace):
    """The validated Scenario that the scenario flags in ``args`` describe."""
    from .scenario import Scenario

    scenario = Scenario(**{field: getattr(args, field) for _, field, _ in SCENARIO_FLAGS})
    scenario.validate()
    return scenario


def scenario_argv(scenario) -> list[str]:
    """The scenario flags that reproduce ``scenario`` on another command line."""
    argv = []
    for flag, field, _ in SCENARIO_FLAGS:
        argv += [flag, repr(getattr(scenario, field))]
    return argv
