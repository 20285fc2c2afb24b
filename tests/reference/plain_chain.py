"""A plain reference for the chain on the coil-in and on the turn-around, independent of dragon_mj.

The paths are built here from the problem's geometry, in plain Python floats (no numpy, no dragon_mj), each
point a function of its arc length s (m): the coil-in spiral r = p theta / (2 pi), and the question-4 path
(coil-in spiral, two tangent arcs, the coil-out spiral). Each rear handle is found on its own, one handle
and one moment at a time: step back along s from one handle distance behind the front (a chord is never
longer than its arc, so no root is nearer) until the chord exceeds the handle distance, then bisect that
bracket down to the floats. Slow and obviously right; a pair of roots closer together than one step (a
fold of the path, which question 4 proves the dragon never meets) would be missed.
"""

from __future__ import annotations

import math

# Steps (m of arc length) of the walk back from one handle distance behind the front.
STEP_M = 0.005
# The bisection stops when the bracket is this narrow (m), or a few floats wide far along the path.
WIDTH_M = 1e-12


def spiral_length(b: float, theta: float) -> float:
    """Arc length (m) of r = b theta from the centre to ``theta`` >= 0 (rad)."""
    return 0.5 * b * (theta * math.sqrt(1.0 + theta * theta) + math.asinh(theta))


def spiral_angle(b: float, length: float) -> float:
    """The ``theta`` (rad) at arc length ``length`` >= 0 (m) from the centre: Newton's method from
    sqrt(2 length / b), which bounds it above (the length is at least b theta^2 / 2 and convex in theta, so
    the iterates fall monotonically to the root)."""
    theta = math.sqrt(2.0 * length / b)
    for _ in range(100):
        step = (spiral_length(b, theta) - length) / (b * math.sqrt(1.0 + theta * theta))
        theta -= step
        if abs(step) <= 1e-16 * max(theta, 1.0):
            break
    return theta


class CoilIn:
    """The coil-in spiral of pitch ``pitch`` (m), walked inward from polar angle ``theta0`` (rad); s is the arc
    length walked from there (negative behind the start)."""

    def __init__(self, pitch: float, theta0: float):
        self.b = pitch / (2.0 * math.pi)
        self.start = spiral_length(self.b, theta0)

    def point(self, s: float) -> tuple[float, float]:
        theta = spiral_angle(self.b, self.start - s)
        return self.b * theta * math.cos(theta), self.b * theta * math.sin(theta)


class TurnAround:
    """The question-4 path for spiral pitch ``pitch`` (m), turn-around radius ``radius`` (m) and arc radius
    ratio ``ratio``; s = 0 at the entry A, where the coil-in spiral (r = b theta, walked inward) meets the
    circle, the arcs from s = 0 to the exit B = -A, then the coil-out spiral (the coil-in one turned by pi,
    walked outward).

    The arcs: the walking tangent t is the same at A and at B, n is its normal with (B - A) . n > 0, the
    centres are C1 = A + r1 n and C2 = B - r2 n, and the arcs touch where |C2 - C1| = r1 + r2, so
    r1 + r2 = |B - A|^2 / (2 (B - A) . n).
    """

    def __init__(self, pitch: float, radius: float, ratio: float):
        b = self.b = pitch / (2.0 * math.pi)
        theta = radius / b
        self.entry_length = spiral_length(b, theta)
        ax, ay = b * theta * math.cos(theta), b * theta * math.sin(theta)
        # Walking inward, theta falls: the tangent is -dP/dtheta.
        tx, ty = -(math.cos(theta) - theta * math.sin(theta)), -(math.sin(theta) + theta * math.cos(theta))
        norm = math.hypot(tx, ty)
        tx, ty = tx / norm, ty / norm
        dx, dy = -2.0 * ax, -2.0 * ay
        nx, ny = -ty, tx
        if dx * nx + dy * ny < 0:
            nx, ny = -nx, -ny
        total = (dx * dx + dy * dy) / (2.0 * (dx * nx + dy * ny))
        r2 = total / (1.0 + ratio)
        r1 = total - r2
        c1 = (ax + r1 * nx, ay + r1 * ny)
        c2 = (-ax - r2 * nx, -ay - r2 * ny)
        wx, wy = (c2[0] - c1[0]) / total, (c2[1] - c1[1]) / total
        turn1 = 1.0 if tx * ny - ty * nx > 0 else -1.0
        # Arc 1 from the radial direction -n to w, arc 2 from -w to n, turning opposite ways.
        self.arcs = [(c1, r1, math.atan2(-ny, -nx), turn1, _swept(-nx, -ny, wx, wy, turn1) * r1),
                     (c2, r2, math.atan2(-wy, -wx), -turn1, _swept(-wx, -wy, nx, ny, -turn1) * r2)]
        self.length = self.arcs[0][4] + self.arcs[1][4]

    def point(self, s: float) -> tuple[float, float]:
        b = self.b
        if s < 0.0:
            theta = spiral_angle(b, self.entry_length - s)
            return b * theta * math.cos(theta), b * theta * math.sin(theta)
        if s >= self.length:
            theta = spiral_angle(b, self.entry_length + (s - self.length))
            return -b * theta * math.cos(theta), -b * theta * math.sin(theta)
        (cx, cy), r, start, turn, _ = self.arcs[0] if s < self.arcs[0][4] else self.arcs[1]
        along = s if s < self.arcs[0][4] else s - self.arcs[0][4]
        angle = start + turn * along / r
        return cx + r * math.cos(angle), cy + r * math.sin(angle)


def _swept(ux: float, uy: float, vx: float, vy: float, turn: float) -> float:
    """Angle (rad, in [0, 2 pi)) from unit direction u to v turning ``turn`` (+1 counter-clockwise)."""
    return (turn * math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)) % (2.0 * math.pi)


def rear_handle(path, front_s: float, distance: float) -> float:
    """Arc length (m) of the nearest point behind ``front_s`` at chord ``distance`` (m) from it."""
    fx, fy = path.point(front_s)

    def far(s: float) -> bool:
        x, y = path.point(s)
        return math.hypot(x - fx, y - fy) > distance

    hi = front_s - distance                   # chord <= arc: not farther than the distance
    lo = hi - STEP_M
    while not far(lo):
        hi, lo = lo, lo - STEP_M
    while hi - lo > max(WIDTH_M, 4.0 * math.ulp(abs(lo))):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        lo, hi = (mid, hi) if far(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def handle_arclengths(path, head_s: float, distances) -> list[float]:
    """Every handle's arc length (m), the head's front handle at ``head_s``, each behind the one ahead."""
    out = [float(head_s)]
    for d in distances:
        out.append(rear_handle(path, out[-1], float(d)))
    return out


def handle_points(path, head_s: float, distances) -> list[tuple[float, float]]:
    """Every handle's point (m) of :func:`handle_arclengths`."""
    return [path.point(s) for s in handle_arclengths(path, head_s, distances)]
