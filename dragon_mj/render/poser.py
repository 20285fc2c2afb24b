"""Posing the staged dragon frame by frame: handles, speed colours, chase rig, and what to write on it."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .cameras import place_chase_rig, project
from .colors import COLLISION_RGBA, COLLISION_TEXT_RGB, bench_speed_ratios, speed_colors
from .errors import RenderError

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    from ..chain import ChainState
    from ..search.termination import Termination
    from ..sim import DragonSim


class Stager:
    """Poses the staged dragon for one frame and says how to draw it.

    Args:
      sim: the dragon on the stage.
      state: every handle at every frame time.
      termination: the first contact to highlight from its time on, or None.
      scene: the scene name, for the caption.
      disc_radius_m: radius of the turn-around space drawn (m), for the caption.
    """

    def __init__(self, sim: "DragonSim", state: "ChainState", termination: Termination | None, scene: str,
                 disc_radius_m: float | None = None):
        model = sim.model
        self.sim, self.state, self.disc_radius_m = sim, state, disc_radius_m
        self.k = 0  # the frame posed last
        self.ratio = bench_speed_ratios(state.speed_mps)
        self.termination, self.scene = termination, scene
        names = sim.geometry.names
        self.look_ids = np.array([model.geom(f"{n}_look").id for n in names])
        self.bench_centre_z = np.array([model.geom_pos[g][2] for g in self.look_ids])
        self.base_rgba = model.geom_rgba[self.look_ids].copy()
        if termination is not None:
            for b in termination.benches:
                if not 1 <= b <= len(names):
                    raise RenderError(f"termination bench {b} is not a bench of this {len(names)}-bench dragon")

    def pose(self, k: int) -> None:
        """Pose frame ``k`` (benches, chase rig, cameras) and colour the benches by speed."""
        import mujoco

        model, data = self.sim.model, self.sim.data
        self.k = k
        xy = self.state.xy_m[:, k]
        place_chase_rig(model, data, xy)
        self.sim.set_handles(xy)
        mujoco.mj_camlight(model, data)
        rgba = speed_colors(self.ratio[:, k])
        if self.highlighted(k):
            for b in self.termination.benches:
                rgba[b - 1] = COLLISION_RGBA
        model.geom_rgba[self.look_ids] = rgba

    def highlighted(self, k: int) -> bool:
        """Whether frame ``k`` is at or after the first contact."""
        return self.termination is not None and self.state.times_s[k] >= self.termination.time_s - 1e-9

    def caption(self, k: int) -> list[tuple[str, tuple[int, int, int]]]:
        """The lines written on frame ``k``."""
        t = float(self.state.times_s[k])
        title = {"coil": "coiling in", "turn": "turning around"}[self.scene]
        lines = [(f"{title}   t = {t:8.2f} s", (255, 255, 255)),
                 (f"head speed {self.state.speed_mps[0, k]:.3f} m/s", (255, 255, 255))]
        if self.scene == "turn":
            lines.append((f"shaded disc: the turn-around space, {2 * self.disc_radius_m:g} m across",
                          (200, 200, 215)))
        if self.highlighted(k):
            a, b = self.termination.benches
            lines.append((f"first contact at {self.termination.time_s:.2f} s: benches {a} and {b}",
                          COLLISION_TEXT_RGB))
        return lines

    def head_label(self, camera: str, width: int, height: int) -> list[tuple[str, np.ndarray]]:
        """The ``head`` label at the head's front handle in the image."""
        point = np.array([[*self.state.xy_m[0, self.k], self.bench_centre_z[0]]])
        return [("head", project(self.sim.model, self.sim.data, camera, point, width, height)[0])]

    def rings(self, camera: str, width: int, height: int) -> tuple[np.ndarray | None, float]:
        """Pixel centres of the colliding benches (or None) and a ring radius of about one bench length."""
        if self.termination is None:
            return None, 0.0
        data = self.sim.data
        ids = [self.sim.geometry.body_ids[b - 1] for b in self.termination.benches]
        centres = np.array([data.xpos[i] + (0.0, 0.0, z) for i, z in
                            zip(ids, self.bench_centre_z[[b - 1 for b in self.termination.benches]])])
        px = project(self.sim.model, data, camera, centres, width, height)
        length = float(self.sim.geometry.handle_distance_m[self.termination.benches[1] - 1])
        edge = project(self.sim.model, data, camera, centres[:1] + (length * 0.6, 0.0, 0.0), width, height)
        radius = float(np.hypot(*(edge[0] - px[0]))) if np.all(np.isfinite(edge)) else 8.0
        return px, radius
