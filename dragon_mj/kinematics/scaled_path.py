"""A path in a rescaled parameter: the same curve, u multiplied by a constant (for the turn-around's joints)."""

from __future__ import annotations

import numpy as np

from dragon_mj.kinematics.paths import Path


class ScaledPath(Path):
    """The same curve as ``path`` in the parameter u = ``scale`` * (the path's own u).

    A composite path whose pieces have parameters in different units (radians
    on a spiral, metres on an arc) is smoother in its global parameter when
    each piece is scaled so that ds/du matches at the joints; the chain
    solver's parameter extrapolation then carries across the joints.

    Args:
      path: the curve.
      scale: the factor, > 0 (keeps the walking direction).
    """

    def __init__(self, path: Path, scale: float):
        if not scale > 0:
            raise ValueError(f"the parameter scale must be positive, got {scale}")
        self.path = path
        self.scale = float(scale)

    def point_at(self, u):
        return self.path.point_at(np.asarray(u, dtype=float) / self.scale)

    def velocity_at(self, u):
        return self.path.velocity_at(np.asarray(u, dtype=float) / self.scale) / self.scale

    def frame_at(self, u):
        x, y, dx, dy = self.path.frame_at(np.asarray(u, dtype=float) / self.scale)
        return x, y, dx / self.scale, dy / self.scale

    def arclength(self, u):
        return self.path.arclength(np.asarray(u, dtype=float) / self.scale)

    def param(self, s):
        return self.scale * self.path.param(s)

    def polar_form(self):
        form = self.path.polar_form()
        if form is None:
            return None
        cx, cy, rho0, rho1, phi0, phi1 = form
        return cx, cy, rho0, rho1 / self.scale, phi0, phi1 / self.scale
