"""The scenario: every parameter of the five questions, in SI units.

One dataclass holds them all; the CLI mirrors it and no other module
declares its own copy of a number. Defaults are those of the problem
(CUMCM 2024 A).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .errors import DragonError


class ScenarioError(DragonError, ValueError):
    """A scenario parameter is out of range; the message names it."""


@dataclasses.dataclass(frozen=True)
class Scenario:
    """Parameters of the coil-in, the turn-around and the searches.

    Attributes:
      pitch_m: coil-in spiral pitch for questions 1 and 2 (m).
      head_speed_mps: speed of the head's front handle along the path (m/s).
      start_turn: the head starts on the positive x axis on this turn of the
        spiral, at polar angle 2*pi*start_turn (16 puts it at 8.8 m with 0.55 m pitch).
      q1_end_s: question 1 reports every whole second from 0 to this (s).
      turn_pitch_m: spiral pitch of questions 4 and 5 (m).
      turn_diameter_m: diameter of the turn-around disc centred at the spiral centre (m).
      radius_ratio: radius of the first turn-around arc over the second's.
      q4_start_s, q4_end_s: question 4 reports every whole second in this range (s),
        time 0 when the head's front handle starts the turn.
      speed_limit_mps: largest allowed handle speed in question 5 (m/s).
      min_pitch_bounds_m: pitch range searched in question 3 (m).
    """

    pitch_m: float = 0.55
    head_speed_mps: float = 1.0
    start_turn: float = 16.0
    q1_end_s: float = 300.0
    turn_pitch_m: float = 1.7
    turn_diameter_m: float = 9.0
    radius_ratio: float = 2.0
    q4_start_s: float = -100.0
    q4_end_s: float = 100.0
    speed_limit_mps: float = 2.0
    min_pitch_bounds_m: tuple[float, float] = (0.30, 0.55)

    def validate(self) -> None:
        """Raise ScenarioError naming the first parameter out of range."""
        positive = ("pitch_m", "head_speed_mps", "start_turn", "turn_pitch_m", "turn_diameter_m",
                    "radius_ratio", "speed_limit_mps")
        flags = {"pitch_m": "--pitch", "head_speed_mps": "--head-speed", "start_turn": "--start-turn",
                 "turn_pitch_m": "--turn-pitch", "turn_diameter_m": "--turn-diameter",
                 "radius_ratio": "--radius-ratio", "speed_limit_mps": "--speed-limit"}
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ScenarioError(f"{flags[name]} must be a positive number, got {value}")
        if not self.q1_end_s >= 0:
            raise ScenarioError(f"the question-1 end time must be >= 0 s, got {self.q1_end_s}")
        if not self.q4_start_s <= self.q4_end_s:
            raise ScenarioError("the question-4 time range is empty")
        lo, hi = self.min_pitch_bounds_m
        if not 0 < lo < hi:
            raise ScenarioError(f"the question-3 pitch range must satisfy 0 < low < high, got {lo}, {hi}")

    @property
    def start_theta_rad(self) -> float:
        """Polar angle of the head's front handle at time 0 on the coil-in spiral (radians)."""
        return 2.0 * math.pi * self.start_turn

    @property
    def turn_radius_m(self) -> float:
        """Radius of the turn-around disc (m)."""
        return self.turn_diameter_m / 2.0

    def q1_times_s(self) -> np.ndarray:
        """Whole seconds 0 .. q1_end_s."""
        return np.arange(0.0, math.floor(self.q1_end_s) + 1.0)

    def q4_times_s(self) -> np.ndarray:
        """Whole seconds q4_start_s .. q4_end_s."""
        return np.arange(math.ceil(self.q4_start_s), math.floor(self.q4_end_s) + 1.0)
