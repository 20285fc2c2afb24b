"""Turning around (question 4): the S-shaped turn-around curve and the motion on it.

The coil-in spiral is walked inward until it meets the turn-around disc (radius R) at the entry A; the
coil-out spiral, the coil-in one turned by pi about the centre and walked outward, leaves the disc at the
exit B = -A. Inside the disc the path is two tangent circular arcs, S-shaped, with radii r1 = ratio * r2:
:func:`build_turn` constructs them exactly, and their length (r1 + r2) * alpha is the same for every
ratio (the derivation: docs/kinematics/turn.md). :class:`TurnMotion` is the dragon walking that path.

Time 0 is the moment the head's front handle reaches A; the path's arc length
s is 0 there, negative on the coil-in spiral and growing through the arcs and
out along the coil-out spiral.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics import chain
from dragon_mj.errors import DragonError
from dragon_mj.kinematics.benches import DragonGeometry
from dragon_mj.kinematics.paths import CircularArc, CompositePath
from dragon_mj.kinematics.scaled_path import ScaledPath
from dragon_mj.kinematics.spiral import ArchimedeanSpiral
from dragon_mj.scenario import Scenario

PIECE_NAMES = ("coil-in spiral", "arc 1", "arc 2", "coil-out spiral")
# Radius ratios probed to show, by computation, that the length does not depend on the ratio.
PROBE_RATIOS = tuple(float(k) for k in np.geomspace(0.125, 8.0, 13))
# Largest spread of lengths (m) across ratios still called "the same length" (rounding only).
_SAME_LENGTH_TOL_M = 1e-9
# Largest |sin| of the angle between the entry and exit tangents accepted as parallel.
_PARALLEL_TOL = 1e-12


class TurnError(DragonError, ValueError):
    """The turn-around curve cannot be built from these parameters; the message says why."""


@dataclasses.dataclass(frozen=True)
class TurnGeometry:
    """The two-arc turn-around curve between the coil-in and the coil-out spirals.

    Attributes:
      pitch_m: spiral pitch (m).
      radius_m: radius of the turn-around disc (m); entry and exit lie on its boundary.
      ratio: r1 / r2.
      entry_theta_rad: polar angle theta of the spirals (before rotation) at the entry and exit (rad).
      entry_xy_m: entry point A, on the coil-in spiral (m).
      exit_xy_m: exit point B, on the coil-out spiral (m).
      radii_m: (r1, r2), the arc radii (m).
      centres_m: ((x, y) of arc 1's centre, (x, y) of arc 2's centre) (m).
      tangent_point_m: where the arcs touch (m).
      turns: (+1 counter-clockwise / -1 clockwise) for arc 1 and arc 2.
      swept_rad: (angle swept by arc 1, by arc 2) (rad).
      arc_lengths_m: (length of arc 1, of arc 2) (m).
      length_m: turn-around length, arc 1 plus arc 2 (m).
    """

    pitch_m: float
    radius_m: float
    ratio: float
    entry_theta_rad: float
    entry_xy_m: tuple[float, float]
    exit_xy_m: tuple[float, float]
    radii_m: tuple[float, float]
    centres_m: tuple[tuple[float, float], tuple[float, float]]
    tangent_point_m: tuple[float, float]
    turns: tuple[float, float]
    swept_rad: tuple[float, float]
    arc_lengths_m: tuple[float, float]
    length_m: float

    @property
    def radii_sum_m(self) -> float:
        """r1 + r2 (m): fixed by the entry and exit points and their tangent."""
        return self.radii_m[0] + self.radii_m[1]

    def shortening(self, ratios=PROBE_RATIOS) -> dict:
        """Whether re-proportioning the arcs (all parts kept tangent) can shorten the turn.

        Computes the length for each of ``ratios`` and compares.

        Args:
          ratios: radius ratios r1/r2 to try (each > 0).

        Returns:
          ``{"can_shorten": bool, "reason": str, "ratios": [...], "lengths_m": [...],
          "length_spread_m": float}``.
        """
        ratios = [float(k) for k in ratios]
        lengths = lengths_by_ratio(self.pitch_m, self.radius_m, ratios)
        spread = float(np.max(lengths) - np.min(lengths))
        can_shorten = bool(np.min(lengths) < self.length_m - _SAME_LENGTH_TOL_M)
        alpha = self.swept_rad[0]
        if can_shorten:
            reason = (f"a ratio of {ratios[int(np.argmin(lengths))]:.6g} gives {np.min(lengths):.6f} m, "
                      f"shorter than {self.length_m:.6f} m")
        else:
            reason = (f"no: the entry and exit points and their common tangent fix r1 + r2 = "
                      f"|B-A|^2 / (2 (B-A).n) = {self.radii_sum_m:.6f} m and the angle each arc sweeps, "
                      f"{alpha:.6f} rad, so the length (r1 + r2) * angle = {self.length_m:.6f} m is the "
                      f"same for every radius ratio (over ratios {min(ratios):g}..{max(ratios):g} the "
                      f"lengths differ by {spread:.1e} m); only the split between the arcs changes")
        return {"can_shorten": can_shorten, "reason": reason, "ratios": ratios,
                "lengths_m": [float(v) for v in lengths], "length_spread_m": spread}

    def summary(self) -> dict:
        """The question-4 geometry as plain data (for printing and summary.json).

        Returns:
          A dict with ``turn_length_m``, ``arc_radii_m``, ``arc_centres_m``,
          ``tangent_point_m``, ``entry_xy_m``, ``exit_xy_m``, ``swept_rad``,
          ``arc_lengths_m``, ``radius_ratio``, ``can_shorten``, ``reason`` and
          ``lengths_by_ratio`` (the probed ratios and their lengths, m).
        """
        short = self.shortening()
        return {
            "turn_length_m": self.length_m,
            "arc_radii_m": list(self.radii_m),
            "arc_centres_m": [list(c) for c in self.centres_m],
            "tangent_point_m": list(self.tangent_point_m),
            "entry_xy_m": list(self.entry_xy_m),
            "exit_xy_m": list(self.exit_xy_m),
            "swept_rad": list(self.swept_rad),
            "arc_lengths_m": list(self.arc_lengths_m),
            "radius_ratio": self.ratio,
            "can_shorten": short["can_shorten"],
            "reason": short["reason"],
            "lengths_by_ratio": {"ratios": short["ratios"], "lengths_m": short["lengths_m"]},
        }


def coil_in_spiral(pitch_m: float) -> ArchimedeanSpiral:
    """The coil-in spiral r = p*theta/(2 pi), walked inward (clockwise)."""
    return ArchimedeanSpiral(pitch_m)


def coil_out_spiral(pitch_m: float) -> ArchimedeanSpiral:
    """The coil-out spiral: the coil-in one turned by pi about the centre, walked outward."""
    return ArchimedeanSpiral(pitch_m, outward=True, rotation_rad=np.pi)


def _unit_tangent(spiral: ArchimedeanSpiral, u: float) -> np.ndarray:
    v = spiral.velocity_at(np.array(u))
    return v / np.linalg.norm(v)


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _swept(start: np.ndarray, end: np.ndarray, turn: float) -> float:
    """Angle (rad, in [0, 2 pi)) from unit direction ``start`` to ``end`` turning ``turn`` (+1 ccw)."""
    angle = np.arctan2(_cross(start, end), float(start @ end))
    return float(np.mod(turn * angle, 2.0 * np.pi))


def _pair(v: np.ndarray) -> tuple[float, float]:
    return float(v[0]), float(v[1])


def build_turn(pitch_m: float, radius_m: float, ratio: float) -> TurnGeometry:
    """The two-arc turn-around curve, by the exact construction of docs/kinematics/turn.md.

    Args:
      pitch_m: spiral pitch (m), > 0.
      radius_m: turn-around disc radius (m), > 0.
      ratio: radius of arc 1 over radius of arc 2, > 0.

    Returns:
      The :class:`TurnGeometry`.

    Raises:
      TurnError: on a non-positive parameter, or when the entry and exit
        tangents are not parallel (cannot happen for a spiral turned by pi).
    """
    for name, value in (("pitch", pitch_m), ("turn-around radius", radius_m), ("radius ratio", ratio)):
        if not (np.isfinite(value) and value > 0):
            raise TurnError(f"the {name} must be a positive number, got {value}")
    coil_in, coil_out = coil_in_spiral(pitch_m), coil_out_spiral(pitch_m)
    theta = radius_m / coil_in.b
    u_in, u_out = float(coil_in.u_at_theta(theta)), float(coil_out.u_at_theta(theta))
    a = coil_in.point_at(np.array(u_in))
    b = coil_out.point_at(np.array(u_out))
    t = _unit_tangent(coil_in, u_in)
    if abs(_cross(t, _unit_tangent(coil_out, u_out))) > _PARALLEL_TOL:
        raise TurnError("the entry and exit tangents are not parallel")
    d = b - a
    n = np.array([-t[1], t[0]])
    if d @ n < 0:
        n = -n
    total = float(d @ d) / (2.0 * float(d @ n))
    r2 = total / (1.0 + ratio)
    r1 = total - r2
    c1, c2 = a + r1 * n, b - r2 * n
    w = (c2 - c1) / total
    touch = c1 + r1 * w
    turn1 = float(np.sign(_cross(t, n)))
    swept1 = _swept(-n, w, turn1)
    swept2 = _swept(-w, n, -turn1)
    lengths = (r1 * swept1, r2 * swept2)
    return TurnGeometry(
        pitch_m=float(pitch_m), radius_m=float(radius_m), ratio=float(ratio), entry_theta_rad=float(theta),
        entry_xy_m=_pair(a), exit_xy_m=_pair(b), radii_m=(r1, r2),
        centres_m=(_pair(c1), _pair(c2)), tangent_point_m=_pair(touch), turns=(turn1, -turn1),
        swept_rad=(swept1, swept2), arc_lengths_m=lengths, length_m=lengths[0] + lengths[1])


def lengths_by_ratio(pitch_m: float, radius_m: float, ratios) -> np.ndarray:
    """Turn-around length (m) for each radius ratio in ``ratios``, shape (len(ratios),)."""
    return np.array([build_turn(pitch_m, radius_m, float(k)).length_m for k in ratios])


def _arc(turn: TurnGeometry, k: int, start_xy: tuple[float, float]) -> CircularArc:
    centre = np.asarray(turn.centres_m[k])
    rel = np.asarray(start_xy) - centre
    return CircularArc(centre, turn.radii_m[k], float(np.arctan2(rel[1], rel[0])), turn.turns[k])


def turn_path(turn: TurnGeometry) -> CompositePath:
    """The whole question-4 path: coil-in spiral, arc 1, arc 2, coil-out spiral.

    Arc length s is 0 at the entry point (the head starts the turn there),
    ``turn.arc_lengths_m[0]`` at the tangent point and ``turn.length_m`` at the
    exit; the coil-in spiral extends backward and the coil-out spiral forward
    without end.

    The parameter u is the arc length on the arcs (m); on the spirals it is
    theta scaled by ds/dtheta at the entry and exit (so u is metres to first
    order at the joints and ds/du = 1 on both sides of every joint), which keeps
    the chain solver's parameter extrapolation accurate across the joints.
    """
    coil_in, coil_out = coil_in_spiral(turn.pitch_m), coil_out_spiral(turn.pitch_m)
    theta = turn.entry_theta_rad
    scale = coil_in.b * float(np.sqrt(1.0 + theta * theta))  # ds/dtheta at the entry and exit (m/rad)
    arc1 = _arc(turn, 0, turn.entry_xy_m)
    arc2 = _arc(turn, 1, turn.tangent_point_m)
    joints = [(scale * float(coil_in.u_at_theta(theta)), 0.0),
              (turn.arc_lengths_m[0], 0.0),
              (turn.arc_lengths_m[1], scale * float(coil_out.u_at_theta(theta)))]
    return CompositePath([ScaledPath(coil_in, scale), arc1, arc2, ScaledPath(coil_out, scale)], joints)


class TurnMotion:
    """The dragon walking the question-4 path, the head at constant speed.

    Time 0 is when the head's front handle reaches the entry point (s = 0);
    its arc length is ``head_speed_mps * t``.

    Args:
      geometry: the dragon, read from its model.
      scenario: turn pitch, turn-around diameter, radius ratio and head speed; vary one with
        ``dataclasses.replace``.
    """

    def __init__(self, geometry: DragonGeometry, scenario: Scenario):
        self.geometry = geometry
        self.scenario = scenario
        self.head_speed_mps = float(scenario.head_speed_mps)
        self.turn = build_turn(scenario.turn_pitch_m, scenario.turn_radius_m, scenario.radius_ratio)
        self.path = turn_path(self.turn)

    def head_s(self, times_s: np.ndarray) -> np.ndarray:
        """Arc length (m) of the head's front handle at ``times_s`` (s)."""
        return self.head_speed_mps * np.asarray(times_s, dtype=float)

    def states(self, times_s: np.ndarray, benches: int | None = None) -> chain.ChainState:
        """Every handle's position (m), speed and velocity (m/s) at ``times_s`` (s).

        Args:
          times_s: the times (s).
          benches: only the first this many benches (their handles), all by default.
        """
        times_s = np.atleast_1d(np.asarray(times_s, dtype=float))
        return chain.solve(self.path, self.head_s(times_s), self.geometry.handle_distance_m[:benches],
                           self.head_speed_mps, times_s)

    def piece_of(self, u: np.ndarray) -> np.ndarray:
        """Index into :data:`PIECE_NAMES` of the path piece holding each parameter ``u``."""
        return self.path.piece_index(np.asarray(u, dtype=float))
