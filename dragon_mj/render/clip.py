"""One clip: staging the dragon and solving its motion at every frame time (:func:`prepare_clip`),
then rendering it to an MP4 (:func:`render_clip`)."""

from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from ..scenario import Scenario
from .cameras import frame_top_camera, scene_option
from .encode import encode_frames
from .gl import choose_gl
from .overlay import Overlay
from .scenes import default_end, default_start, find_first_contact, scene_motion
from .spec import ClipSpec, frame_times
from .stager import Stager
from .stage import load_staged_model

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    import mujoco

    from ..search.termination import Termination
    from ..sim import DragonSim


@dataclasses.dataclass(frozen=True)
class ClipResult:
    """What a render produced.

    Attributes:
      path: the MP4 written.
      frames: frames in the MP4 (held frames included).
      times_s: simulation time of each rendered frame (s).
      width, height: frame size (pixels).
      backend: the OpenGL backend that ran (``egl`` or ``osmesa``) and its renderer string.
      wall_s: seconds spent in the frame loop (pose, render, overlay, encode).
      render_s: of which in ``mujoco.Renderer`` (update_scene and render).
      encode_s: of which handing frames to ffmpeg (blocks while the encoder is behind).
      frames_per_s: rendered frames per second of wall time of the loop.
      termination_s: the first-contact time shown (s), or None.
    """

    path: Path
    frames: int
    times_s: np.ndarray
    width: int
    height: int
    backend: str
    wall_s: float
    render_s: float
    encode_s: float
    frames_per_s: float
    termination_s: float | None

    def summary_line(self) -> str:
        """The line printed when a clip is written."""
        return (f"wrote {self.path}: {self.frames} frames of {self.width}x{self.height}, "
                f"t = {self.times_s[0]:.2f} .. {self.times_s[-1]:.2f} s; "
                f"{self.frames_per_s:.1f} frames/s ({len(self.times_s)} frames in {self.wall_s:.2f} s, "
                f"of which renderer {self.render_s:.2f} s, encoder {self.encode_s:.2f} s) via {self.backend}")


@dataclasses.dataclass
class Clip:
    """A clip ready to render: the staged model posed frame by frame.

    Attributes:
      spec: what was asked for.
      sim: the dragon on the stage (``sim.model`` holds the stage's cameras).
      times_s: simulation time of each frame (s).
      termination: the first contact highlighted from its time on, or None.
      backend: the OpenGL backend chosen.
    """

    spec: ClipSpec
    sim: "DragonSim"
    times_s: np.ndarray
    termination: Termination | None
    backend: str
    _stager: Stager
    _overlay: Overlay
    _option: "mujoco.MjvOption"

    @property
    def model(self) -> "mujoco.MjModel":
        """The staged model."""
        return self.sim.model

    def pose(self, k: int) -> None:
        """Pose frame ``k``: benches, colours, chase rig and cameras (``sim.data`` then holds it)."""
        self._stager.pose(k)

    def scene_option(self) -> "mujoco.MjvOption":
        """The visual options the frames are rendered with."""
        return self._option

    def frame(self, renderer, k: int) -> tuple[np.ndarray, float]:
        """Frame ``k`` as RGB pixels (height, width, 3), and the seconds spent in ``renderer``."""
        spec, stager = self.spec, self._stager
        stager.pose(k)
        t0 = time.perf_counter()
        renderer.update_scene(self.sim.data, camera=spec.camera, scene_option=self._option)
        pixels = renderer.render()
        render_s = time.perf_counter() - t0
        rings, radius = stager.rings(spec.camera, spec.width, spec.height) if stager.highlighted(k) else (None, 0.0)
        labels = stager.head_label(spec.camera, spec.width, spec.height)
        return self._overlay.draw(pixels, stager.caption(k), rings, radius, labels), render_s


def prepare_clip(spec: ClipSpec = ClipSpec(), model_path: Path | None = None,
                 scenario: Scenario | None = None) -> Clip:
    """Check the request, choose the GL backend, stage the dragon and solve its motion at every frame time.

    Args:
      spec: what to render (scene, times, frame rate, size, camera, output).
      model_path: the dragon MJCF (default: :func:`dragon_mj.model.default_model_path`).
      scenario: the parameters (default: the problem's).

    Raises:
      RenderError, ScenarioError, ModelError: bad input (all DragonError; the message names it).
      GLUnavailable: no off-screen OpenGL on this machine.
      ChainError: the dragon cannot be placed at a requested time.
    """
    spec.validate()
    scenario = scenario or Scenario()
    scenario.validate()
    backend = choose_gl()  # before the first mujoco import of this process

    from ..model import default_model_path
    from ..sim import DragonSim

    model_path = Path(model_path) if model_path is not None else default_model_path()
    disc = scenario.turn_radius_m if spec.scene == "turn" else None
    model = load_staged_model(model_path, spec.width, spec.height, disc_radius_m=disc)
    sim = DragonSim(model)
    termination = find_first_contact(model_path, scenario) if spec.scene == "coil" else None
    start_s = spec.start_s if spec.start_s is not None else default_start(spec.scene, scenario)
    end_s = spec.end_s if spec.end_s is not None else default_end(spec.scene, scenario, termination)
    extra = (termination.time_s,) if termination is not None else ()
    times = frame_times(start_s, end_s, spec.fps, spec.speedup, extra)
    if termination is not None and not times[-1] >= termination.time_s - 1e-9:
        termination = None  # the clip ends before the first contact: nothing to highlight
    state = scene_motion(spec.scene, sim.geometry, scenario).states(times)
    stager = Stager(sim, state, termination, spec.scene, disc)
    frame_top_camera(model, state.xy_m, float(sim.geometry.half_width_m.max()), spec.width / spec.height,
                     float(stager.bench_centre_z.max()))
    return Clip(spec, sim, times, termination, backend, stager, Overlay(spec.width, spec.height), scene_option())


def render_clip(spec: ClipSpec = ClipSpec(), model_path: Path | None = None, scenario: Scenario | None = None,
                progress: bool = True, log: Callable[[str], None] | None = None) -> ClipResult:
    """Render one clip to an MP4 (see :func:`prepare_clip` for the arguments and errors).

    Args:
      progress: draw a progress bar on stderr.
      log: where to print the backend line (default: stderr).

    Returns:
      what was written, with its frame rate.
    """
    clip = prepare_clip(spec, model_path, scenario)
    (log or (lambda line: print(line, file=sys.stderr)))(f"render: OpenGL through {clip.backend}")
    hold = int(round(spec.hold_s * spec.fps))
    out = spec.out_path()
    wall_s, render_s, encode_s = encode_frames(spec, out, len(clip.times_s), hold, clip.frame, clip.model, progress)
    return ClipResult(out, len(clip.times_s) + hold, clip.times_s, spec.width, spec.height, clip.backend, wall_s,
                      render_s, encode_s, len(clip.times_s) / wall_s,
                      clip.termination.time_s if clip.termination is not None else None)
