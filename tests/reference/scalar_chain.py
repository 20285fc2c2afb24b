"""A plain scalar reference for the coil-in chain, independent of dragon_mj.kinematics.chain.

One handle at a time, one time at a time: walk outward along the spiral in
small angle steps until the chord exceeds the handle distance, then bisect.
Slow and obviously right; the tests compare the vectorized solver with it.
"""

from __future__ import annotations

import math


def spiral_point(b: float, theta: float) -> tuple[float, float]:
    return b * theta * math.cos(theta), b * theta * math.sin(theta)


def next_theta(b: float, theta: float, distance: float) -> float:
    """Polar angle of the first point behind (outward) at chord ``distance`` from the point at ``theta``."""
    x0, y0 = spiral_point(b, theta)

    def chord(t: float) -> float:
        x, y = spiral_point(b, t)
        return math.hypot(x - x0, y - y0) - distance

    step = 0.01 * distance / max(b * theta, distance)
    lo = theta
    hi = theta + step
    while chord(hi) <= 0:
        lo, hi = hi, hi + step
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if chord(mid) > 0:
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-15 * hi:
            break
    return 0.5 * (lo + hi)


def head_theta(b: float, theta0: float, arc: float) -> float:
    """Polar angle after walking ``arc`` metres inward from ``theta0`` (bisection on the closed-form length)."""
    def length(t: float) -> float:
        return 0.5 * b * (t * math.sqrt(1 + t * t) + math.asinh(t))

    target = length(theta0) - arc
    lo, hi = 0.0, theta0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if length(mid) > target:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def chain_points(pitch: float, theta0: float, speed: float, t: float, distances) -> list[tuple[float, float]]:
    """Every handle at time ``t`` (s), head starting at ``theta0`` and walking inward at ``speed``."""
    b = pitch / (2 * math.pi)
    theta = head_theta(b, theta0, speed * t)
    points = [spiral_point(b, theta)]
    for d in distances:
        theta = next_theta(b, theta, float(d))
        points.append(spiral_point(b, theta))
    return points
