"""The Archimedean spiral r = p*theta/(2 pi) as a path walked inward or outward, and its arc length.

The arc length from the centre is closed-form (:func:`spiral_arclength`); its inverse is Newton's method
from an upper bound (:func:`spiral_theta`), each element on its own.
"""

from __future__ import annotations

import numpy as np

from dragon_mj.kinematics.paths import Path

_NEWTON_MAX_ITER = 60


def spiral_arclength(b: float, theta: np.ndarray) -> np.ndarray:
    """Arc length (m) of r = b*theta from theta = 0 to ``theta`` >= 0 (radians).

    S(theta) = b/2 * (theta*sqrt(1 + theta^2) + asinh(theta)).
    """
    return 0.5 * b * (theta * np.sqrt(1.0 + theta * theta) + np.arcsinh(theta))


def spiral_theta(b: float, s: np.ndarray) -> np.ndarray:
    """Inverse of :func:`spiral_arclength`: theta (radians) at arc length ``s`` >= 0 (m).

    Newton's method from theta0 = sqrt(2 s / b), an upper bound (S(theta) >= b
    theta^2 / 2); S is convex, so the iterates decrease monotonically to the root.
    Each element stops at its own converged step, so its value does not depend
    on the others computed with it.
    """
    s = np.asarray(s, dtype=float)
    if np.any(s < 0):
        raise ValueError("spiral arc length must be >= 0 (the centre is at s = 0)")
    theta = np.sqrt(2.0 * s / b)
    moving = np.ones(theta.shape, dtype=bool)
    for _ in range(_NEWTON_MAX_ITER):
        step = np.where(moving, (spiral_arclength(b, theta) - s) / (b * np.sqrt(1.0 + theta * theta)), 0.0)
        theta = theta - step
        moving &= np.abs(step) > 1e-15 * np.maximum(theta, 1.0)
        if not moving.any():
            break
    return theta


class ArchimedeanSpiral(Path):
    """The spiral r = p*theta/(2 pi), turned by ``rotation`` about the centre.

    Points: (r cos(theta + rotation), r sin(theta + rotation)), r = b*theta,
    b = pitch/(2 pi). Walked inward (clockwise, theta decreasing) by default:
    then u = -theta and s = -S(theta) <= 0, s = 0 at the centre. Walked
    outward: u = theta, s = S(theta).

    Args:
      pitch_m: distance between successive turns (m), > 0.
      outward: walk it from the centre outward.
      rotation_rad: rotation of the whole spiral about the centre (radians).
    """

    def __init__(self, pitch_m: float, outward: bool = False, rotation_rad: float = 0.0):
        if not pitch_m > 0:
            raise ValueError(f"pitch must be positive, got {pitch_m}")
        self.pitch_m = float(pitch_m)
        self.b = self.pitch_m / (2.0 * np.pi)
        self.sign = 1.0 if outward else -1.0
        self.rotation_rad = float(rotation_rad)

    def theta(self, u: np.ndarray) -> np.ndarray:
        """Polar angle of the spiral (radians, before rotation) at parameter ``u``."""
        return self.sign * np.asarray(u, dtype=float)

    def u_at_theta(self, theta: np.ndarray) -> np.ndarray:
        """Parameter at polar angle ``theta`` (radians)."""
        return self.sign * np.asarray(theta, dtype=float)

    def u_at_radius(self, radius_m: np.ndarray) -> np.ndarray:
        """Parameter where the spiral is ``radius_m`` from the centre."""
        return self.u_at_theta(np.asarray(radius_m, dtype=float) / self.b)

    def point_at(self, u):
        theta = self.theta(u)
        phi = theta + self.rotation_rad
        r = self.b * theta
        return np.stack((r * np.cos(phi), r * np.sin(phi)), axis=-1)

    def velocity_at(self, u):
        theta = self.theta(u)
        phi = theta + self.rotation_rad
        c, s = np.cos(phi), np.sin(phi)
        k = self.sign * self.b
        return np.stack((k * (c - theta * s), k * (s + theta * c)), axis=-1)

    def frame_at(self, u):
        theta = self.sign * u
        phi = theta + self.rotation_rad if self.rotation_rad else theta
        c, s = np.cos(phi), np.sin(phi)
        k = self.sign * self.b
        r = self.b * theta
        return r * c, r * s, k * (c - theta * s), k * (s + theta * c)

    def polar_form(self):
        """rho = b theta = b sign u, phi = theta + rotation = sign u + rotation."""
        return 0.0, 0.0, 0.0, self.sign * self.b, self.rotation_rad, self.sign

    def arclength(self, u):
        return self.sign * spiral_arclength(self.b, self.theta(u))

    def param(self, s):
        return self.u_at_theta(spiral_theta(self.b, self.sign * np.asarray(s, dtype=float)))
