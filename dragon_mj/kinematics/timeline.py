"""The show's timeline on the question-4 path: the coil-in to the turn circle, the turn, the tail leaving it.

The head starts ``start_turn`` turns out on the coil-in spiral of the turn pitch and walks it inward at the
head speed; its path length to the turn circle is the spiral's closed-form arc length between the two polar
angles, the turn's duration is the S-curve's length over the head speed, and the tail has left the turn
when the tail's rear handle reaches the exit onto the coil-out spiral: that head position is the root of
the chain's tail parameter, bisected to the resolution of a float. docs/kinematics/timeline.md.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.kinematics.benches import DragonGeometry
from dragon_mj.kinematics.spiral import spiral_arclength
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.kinematics.turn_window import TurnWindowError, scan_window_m, unit_speed_motion
from dragon_mj.scenario import Scenario

# Bisection steps at most (each halves the bracket; a float's resolution comes well before).
_MAX_BISECTIONS = 200


@dataclasses.dataclass(frozen=True)
class Timeline:
    """When the show's parts happen, the head at ``head_speed_mps``; times (s) from the start of the coil-in.

    Attributes:
      head_speed_mps: the head's speed (m/s).
      pitch_m: the spirals' pitch, the turn pitch (m).
      coil_in_length_m: the head's path length from its start to the turn circle (m).
      head_at_turn_circle_s: when the head reaches the turn circle (s): the turn starts.
      turn_length_m: the S-curve's length (m).
      turn_duration_s: the head's time on the S-curve (s).
      head_leaves_turn_s: when the head reaches the coil-out spiral (s).
      tail_leaves_turn_s: when the tail's rear handle reaches the coil-out spiral (s).
      tail_leaves_after_entry_s: the same, from the moment the head starts the turn (question 4's time 0, s).
    """

    head_speed_mps: float
    pitch_m: float
    coil_in_length_m: float
    head_at_turn_circle_s: float
    turn_length_m: float
    turn_duration_s: float
    head_leaves_turn_s: float
    tail_leaves_turn_s: float
    tail_leaves_after_entry_s: float

    def summary(self) -> dict:
        """The timeline as ``summary.json`` holds it (every field, seconds and metres)."""
        return dataclasses.asdict(self)


def coil_in_length_m(scenario: Scenario) -> float:
    """The head's path length (m) from its start to the turn circle on the coil-in spiral of the turn pitch."""
    b = scenario.turn_pitch_m / (2.0 * np.pi)
    start, entry = scenario.start_theta_rad, scenario.turn_radius_m / b
    return float(spiral_arclength(b, np.array(start)) - spiral_arclength(b, np.array(entry)))


def tail_out_head_s_m(motion: TurnMotion) -> float:
    """The head's arc length past the entry (m) when the tail's rear handle reaches the turn's exit.

    Bisected on the chain's tail parameter, from the head at the exit (the tail still inside) to the end of
    the turn's window (:func:`dragon_mj.kinematics.turn_window.scan_window_m`, the tail out), until the
    bracket is a float's resolution.

    Raises:
      TurnWindowError: when the tail is not out at the window's end.
    """
    below, above = motion.turn.length_m, scan_window_m(motion)[1]
    if not _tail_u(motion, above) >= _exit_u(motion):
        raise TurnWindowError(f"the tail has not left the turn when the head is {above:.3f} m past the entry")
    for _ in range(_MAX_BISECTIONS):
        mid = 0.5 * (below + above)
        if not below < mid < above:
            break
        if _tail_u(motion, mid) >= _exit_u(motion):
            above = mid
        else:
            below = mid
    return above


def _exit_u(motion: TurnMotion) -> float:
    return float(motion.path.joint_u[-1])


def _tail_u(motion: TurnMotion, head_s_m: float) -> float:
    """The tail's rear handle's path parameter when the head is at ``head_s_m`` (m)."""
    u = chain.place_handles(motion.path, motion.path.param(np.array([head_s_m])), motion.geometry.handle_distance_m)
    return float(u[-1, 0])


def show_timeline(geometry: DragonGeometry, scenario: Scenario) -> Timeline:
    """The show's :class:`Timeline` for ``geometry`` on ``scenario``'s turn, at its head speed.

    Raises:
      TurnWindowError: when the tail does not leave the turn (:func:`tail_out_head_s_m`).
    """
    motion = unit_speed_motion(geometry, scenario)
    v = float(scenario.head_speed_mps)
    coil_in = coil_in_length_m(scenario)
    turn_length = float(motion.turn.length_m)
    tail_s = tail_out_head_s_m(motion)
    return Timeline(head_speed_mps=v, pitch_m=float(scenario.turn_pitch_m), coil_in_length_m=coil_in,
                    head_at_turn_circle_s=coil_in / v, turn_length_m=turn_length, turn_duration_s=turn_length / v,
                    head_leaves_turn_s=(coil_in + turn_length) / v, tail_leaves_turn_s=(coil_in + tail_s) / v,
                    tail_leaves_after_entry_s=tail_s / v)
