"""Posing the staged dragon frame by frame (handles, colours, cameras) and saying what to write on the frame."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from dragon_mj.outputs.render.cameras import place_chase_rig, project, set_top_camera
from dragon_mj.outputs.render.colors import CONTACT_TEXT_RGB, HEAD_RGBA, TAIL_RGBA, SpeedScale, bench_colors, bench_speed_ratios, rgb255
from dragon_mj.outputs.render.errors import RenderError
from dragon_mj.outputs.render.scenes import shows_contact

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    from dragon_mj.kinematics.chain import ChainState
    from dragon_mj.questions.termination import Termination
    from dragon_mj.driver.sim import DragonSim

WHITE = (255, 255, 255)


class Poser:
    """Poses the staged dragon for one frame and says how to draw it.

    Args:
      sim: the dragon on the stage.
      state: every handle at every frame time.
      termination: the first contact to mark from its time on, or None.
      scene: the scene name, for the caption.
      top_track: the ``top`` camera's position at every frame (:func:`top_camera_track`), or None to leave it.
      disc_radius_m: radius of the turn-around space drawn (m), for the caption.
    """

    def __init__(self, sim: "DragonSim", state: "ChainState", termination: Termination | None, scene: str,
                 top_track: np.ndarray | None = None, disc_radius_m: float | None = None):
        model = sim.model
        self.sim, self.state, self.disc_radius_m = sim, state, disc_radius_m
        self.k = 0  # the frame posed last
        self.ratio = bench_speed_ratios(state.speed_mps)
        self.scale = SpeedScale.fitted(self.ratio)
        self.termination, self.scene, self.top_track = termination, scene, top_track
        names = sim.geometry.names
        self.look_ids = np.array([model.geom(f"{n}_look").id for n in names])
        self.bench_centre_z = np.array([model.geom_pos[g][2] for g in self.look_ids])
        if termination is not None:
            for b in termination.benches:
                if not 1 <= b <= len(names):
                    raise RenderError(f"termination bench {b} is not a bench of this {len(names)}-bench dragon")

    def pose(self, k: int) -> None:
        """Pose frame ``k`` (benches, chase rig, cameras) and colour the benches."""
        import mujoco

        model, data = self.sim.model, self.sim.data
        self.k = k
        xy = self.state.xy_m[:, k]
        place_chase_rig(model, data, xy)
        if self.top_track is not None:
            set_top_camera(model, self.top_track[k], float(self.bench_centre_z.max()))
        self.sim.set_handles(xy)
        mujoco.mj_camlight(model, data)
        contact = self.termination.benches if self.highlighted(k) else None
        model.geom_rgba[self.look_ids] = bench_colors(self.ratio[:, k], self.scale, contact)

    def highlighted(self, k: int) -> bool:
        """Whether frame ``k`` is at or after the first contact."""
        return shows_contact(float(self.state.times_s[k]), self.termination)

    def caption(self, k: int) -> list[tuple[str, tuple[int, int, int]]]:
        """The lines written on frame ``k``."""
        t = float(self.state.times_s[k])
        title = {"coil": "coiling in", "turn": "turning around"}[self.scene]
        lines = [(f"{title}   t = {t:.2f} s", WHITE),
                 (f"head speed {self.state.speed_mps[0, k]:.3f} m/s", WHITE)]
        if self.scene == "turn":
            lines.append((f"shaded disc: turn-around space, {2 * self.disc_radius_m:g} m", (200, 200, 215)))
        if self.highlighted(k):
            a, b = self.termination.benches
            lines.append((f"benches {a} and {b} touch at {self.termination.time_s:.2f} s", CONTACT_TEXT_RGB))
        return lines

    def labels(self, camera: str, width: int, height: int) -> list[tuple[str, np.ndarray, tuple[int, int, int]]]:
        """The ``head`` and ``tail`` labels (text, pixel (column, row), RGB) at their outer handles."""
        xy = self.state.xy_m[:, self.k]
        z = self.bench_centre_z
        points = np.array([[*xy[0], z[0]], [*xy[-1], z[-1]]])
        px = project(self.sim.model, self.sim.data, camera, points, width, height)
        return [("head", px[0], rgb255(HEAD_RGBA)), ("tail", px[1], rgb255(TAIL_RGBA))]

    def contact_centres(self) -> np.ndarray:
        """World centres (m, shape (2, 3)) of the touching benches' boards as posed."""
        data = self.sim.data
        benches = [b - 1 for b in self.termination.benches]
        return np.array([data.geom_xpos[self.look_ids[b]] for b in benches])

    def rings(self, camera: str, width: int, height: int) -> tuple[np.ndarray, float]:
        """Pixel centres (shape (2, 2)) of the touching benches and a ring radius (pixels) of 0.6 bench length."""
        centres = self.contact_centres()
        px = project(self.sim.model, self.sim.data, camera, centres, width, height)
        length = float(self.sim.geometry.handle_distance_m[self.termination.benches[1] - 1])
        edge = project(self.sim.model, self.sim.data, camera, centres[:1] + (length * 0.6, 0.0, 0.0), width, height)
        radius = float(np.hypot(*(edge[0] - px[0]))) if np.all(np.isfinite(edge)) else 8.0
        return px, radius

    def contact_point(self) -> np.ndarray:
        """Where the touching boards are closest (m, (x, y, z) at the benches' height), for the zoomed inset."""
        import mujoco

        model, data = self.sim.model, self.sim.data
        a, b = (int(self.sim.board_geoms[k - 1]) for k in self.termination.benches)
        fromto = np.zeros(6)
        mujoco.mj_geomDistance(model, data, a, b, 1.0, fromto)
        point = (fromto[:3] + fromto[3:]) / 2
        if not np.all(np.isfinite(point)) or not np.any(fromto):
            point = self.contact_centres().mean(axis=0)
        return np.array([point[0], point[1], float(self.bench_centre_z.max())])
