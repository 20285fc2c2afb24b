"""Off-screen MP4 renders of the coiling and the turn-around.

``python -m dragon_mj.render --help`` for the command line; :func:`render_clip`
and :func:`default_clips` for Python (the batch command calls the latter).

The picture: the dragon on the stage of ``render/stage.xml`` (floor, lights,
the ``top`` and ``chase`` cameras), every bench coloured by its speed relative
to the head's (the fixed colour map of :func:`speed_colors`, with its legend
drawn on the frame), the time and the head's speed written on the frame, and,
from the first contact of the coil-in on (question 2), the colliding pair in
green with a ring round each.

Rendering goes through ``mujoco.Renderer`` off-screen. The OpenGL backend is
chosen once per process, before MuJoCo's GL is initialised (MuJoCo reads
``MUJOCO_GL`` when it is first imported, so this module imports MuJoCo only
inside functions): EGL first (a GPU where there is one, else Mesa's llvmpipe
on the CPU), then OSMesa; each is tried in a subprocess first. The MP4 is
written by mediapy through imageio-ffmpeg's ffmpeg, to a temporary file that
is renamed into place only when complete.

Exit status of the command: 0 on success, 2 on bad input (one line on
stderr), 1 when this machine cannot render (one line naming the missing
Debian packages) or ffmpeg fails, 130 when interrupted; on any failure no
file is left at the output path.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Sequence
from xml.sax.saxutils import quoteattr

import numpy as np

from .cli import EXIT_BAD_INPUT, OneLineParser, add_scenario_flags, scenario_argv, scenario_from_args
from .errors import DragonError
from .scenario import Scenario

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    import mujoco

    from .chain import ChainState
    from .sim import DragonSim

REPO = Path(__file__).resolve().parents[1]
# The stage: the checkout's render/stage.xml, else the copy packaged with an installed dragon_mj.
_REPO_STAGE = REPO / "render" / "stage.xml"
STAGE_PATH = _REPO_STAGE if _REPO_STAGE.is_file() else Path(__file__).resolve().parent / "data" / "stage.xml"
# Renders go to the checkout's render/ folder, else to ./render.
DEFAULT_OUT_DIR = REPO / "render" if (REPO / "render").is_dir() else Path("render")

EXIT_OK = 0
EXIT_CANNOT_RENDER = 1
EXIT_INTERRUPTED = 130

SCENES = ("coil", "turn")
CAMERAS = ("top", "chase")
CHASE_RIG = "chase_rig"

# Off-screen OpenGL backends in the order tried, and the Debian packages each needs.
GL_BACKENDS = ("egl", "osmesa")
GL_PACKAGES = {
    "egl": ("libegl1", "libopengl0", "libegl-mesa0", "libgl1-mesa-dri"),
    "osmesa": ("libosmesa6",),
}
GL_PROBE_TIMEOUT_S = 120.0

DEFAULT_FPS = 30.0
DEFAULT_SPEEDUP = 10.0
DEFAULT_WIDTH = 1280
DEFAULT_HEIGHT = 720
MAX_FRAME_SIDE_PX = 8192
MIN_FRAME_SIDE_PX = 16
MAX_FRAMES = 200_000
# H.264 constant rate factor of the MP4 (lower is better; 18..23 is visually clean).
VIDEO_CRF = 20
# x264 speed preset: "veryfast" leaves the CPU to the renderer (on llvmpipe the
# two share the cores) for a slightly larger file than the default "medium".
VIDEO_PRESET = "veryfast"
# Seconds of video the default coil clip holds its last frame (the first contact).
DEFAULT_HOLD_S = 2.0

# Top camera framing: margin around every handle of the clip, as a fraction of the half extent.
TOP_MARGIN = 0.06

# The speed colour map. x = bench speed / head speed; the map is symmetric in
# log scale about x = 1: t = sign(x-1) log10(1 + |x-1|/W) / log10(1 + S/W),
# clipped to [-1, 1], so that both the coil-in's small differences
# (x within 3 % of 1) and the turn-around's large ones (x up to about 1.6)
# read on one fixed scale.
SPEED_RATIO_LINEAR_WIDTH = 1e-3  # W: |x - 1| below this is near-linear
SPEED_RATIO_SPAN = 1.0  # S: |x - 1| at the ends of the map (x = 0 and x = 2)
# Diverging colours along t: slower than the head blue, as fast light grey, faster red.
SPEED_COLOR_STOPS = (
    (-1.0, (0.12, 0.30, 0.80)),
    (-0.5, (0.30, 0.62, 0.95)),
    (0.0, (0.93, 0.93, 0.90)),
    (0.5, (0.98, 0.60, 0.25)),
    (1.0, (0.85, 0.10, 0.12)),
)
LEGEND_TICKS = (0.0, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0)
LEGEND_MINOR_TICKS = (0.999, 1.001)
COLLISION_RGBA = (0.10, 1.00, 0.25, 1.0)
# The turn-around space on the floor (turn scene).
DISC_RGBA = (0.30, 0.30, 0.40, 1.0)
DISC_HALF_THICKNESS_M = 0.005
DISC_SIDES = 128
COLLISION_TEXT_RGB = (90, 255, 110)


class RenderError(DragonError, ValueError):
    """Bad input to a render (a flag, a file, a time range); the message says which and how to fix it."""


class GLUnavailable(RuntimeError):
    """No off-screen OpenGL backend can start here; the message names the missing Debian packages."""


class EncodeError(RuntimeError):
    """ffmpeg failed while writing the MP4 (a full disk, say); nothing was left at the output path."""


# ---------------------------------------------------------------------------
# The clip request


@dataclasses.dataclass(frozen=True)
class ClipSpec:
    """What to render.

    Attributes:
      scene: ``coil`` (coiling in, questions 1-2) or ``turn`` (the turn-around, question 4).
      start_s, end_s: simulation time range (s); frames at ``start_s + k * speedup / fps``
        below ``end_s``. None: the scene's default (coil: 0 s to the termination time;
        turn: the question-4 range).
      fps: frames per second of video.
      speedup: simulation seconds per second of video.
      width, height: frame size (pixels), even numbers.
      camera: ``top`` (the whole dragon) or ``chase`` (follows the head).
      out: the MP4 file; None: ``render/<scene>_<camera>.mp4``.
      hold_s: seconds of video the last frame is held (0: not held).
    """

    scene: str = "coil"
    start_s: float | None = None
    end_s: float | None = None
    fps: float = DEFAULT_FPS
    speedup: float = DEFAULT_SPEEDUP
    width: int = DEFAULT_WIDTH
    height: int = DEFAULT_HEIGHT
    camera: str = "top"
    out: Path | None = None
    hold_s: float = 0.0

    def validate(self) -> None:
        """Raise RenderError naming the first field out of range (times are checked in :func:`frame_times`)."""
        if self.scene not in SCENES:
            raise RenderError(f"unknown scene '{self.scene}' (known: {', '.join(SCENES)})")
        if self.camera not in CAMERAS:
            raise RenderError(f"unknown camera '{self.camera}' (known: {', '.join(CAMERAS)})")
        for name, flag in (("fps", "--fps"), ("speedup", "--speedup")):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise RenderError(f"{flag} must be a positive number, got {value:g}")
        for name in ("width", "height"):
            value = getattr(self, name)
            if not (MIN_FRAME_SIDE_PX <= value <= MAX_FRAME_SIDE_PX) or value % 2:
                raise RenderError(f"--{name} must be an even number of pixels from {MIN_FRAME_SIDE_PX} to "
                                  f"{MAX_FRAME_SIDE_PX} (H.264 in yuv420p), got {value}")
        for name, flag in (("start_s", "--start"), ("end_s", "--end")):
            value = getattr(self, name)
            if value is not None and not math.isfinite(value):
                raise RenderError(f"{flag} must be a finite number of seconds, got {value}")
        if self.start_s is not None and self.end_s is not None and not self.end_s > self.start_s:
            raise RenderError(f"--end ({self.end_s:g} s) must be after --start ({self.start_s:g} s)")
        if not (math.isfinite(self.hold_s) and self.hold_s >= 0):
            raise RenderError(f"--hold must be >= 0 s, got {self.hold_s:g}")
        if self.out is not None:
            if self.out.suffix.lower() != ".mp4":
                raise RenderError(f"--out {self.out} must end in .mp4")
            if self.out.is_dir():
                raise RenderError(f"--out {self.out} is a directory; give a file name ending in .mp4")

    def out_path(self) -> Path:
        """The MP4 file this clip is written to."""
        return self.out if self.out is not None else DEFAULT_OUT_DIR / f"{self.scene}_{self.camera}.mp4"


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


def frame_times(start_s: float, end_s: float, fps: float, speedup: float,
                extra_s: Sequence[float] = ()) -> np.ndarray:
    """Simulation times (s) of the frames: ``start_s + k * speedup / fps`` below ``end_s``.

    Args:
      start_s, end_s: the range (s), ``end_s > start_s``; ``end_s`` itself is not a frame.
      fps: frames per second of video; speedup: simulation seconds per video second.
      extra_s: times (s) inserted in order when inside [start_s, end_s] and not
        already a frame (the first contact, so that it is always shown).

    Raises:
      RenderError: an empty range or too many frames.
    """
    if not end_s > start_s:
        raise RenderError(f"--end ({end_s:g} s) must be after --start ({start_s:g} s)")
    step = speedup / fps
    steps = (end_s - start_s) / step if step > 0 else math.inf
    if not steps <= MAX_FRAMES:
        raise RenderError(f"{steps:.3g} frames is more than {MAX_FRAMES}; lower --fps or raise --speedup")
    count = math.ceil(steps - 1e-9)
    times = start_s + step * np.arange(count)
    extra = [t for t in extra_s if start_s <= t <= end_s and not np.any(np.abs(times - t) < 1e-9 * step)]
    return np.sort(np.concatenate((times, extra))) if extra else times


# ---------------------------------------------------------------------------
# OpenGL backend


_GL_CHOSEN: str | None = None

_GL_PROBE = """
import mujoco
model = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="1"/></worldbody></mujoco>')
with mujoco.Renderer(model, 16, 16) as renderer:
    renderer.update_scene(mujoco.MjData(model))
    renderer.render()
    from OpenGL import GL
    print(GL.glGetString(GL.GL_RENDERER).decode())
"""


def probe_gl(backend: str) -> tuple[bool, str]:
    """Try one off-screen backend in a subprocess.

    Returns:
      (True, the OpenGL renderer string) when a 16x16 frame rendered, else
      (False, the last line of the error).
    """
    env = dict(os.environ, MUJOCO_GL=backend, PYOPENGL_PLATFORM=backend)
    try:
        done = subprocess.run([sys.executable, "-c", _GL_PROBE], env=env, capture_output=True, text=True,
                              timeout=GL_PROBE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return False, f"no frame within {GL_PROBE_TIMEOUT_S:g} s"
    if done.returncode == 0 and done.stdout.strip():
        return True, done.stdout.strip().splitlines()[-1]
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
    detail = lines[-1] if lines else f"exit status {done.returncode}"
    if backend == "osmesa" and "glGetError" in detail:  # PyOpenGL found no libOSMesa.so
        detail = "libOSMesa.so not found"
    return False, detail


def missing_gl_packages(backends: Sequence[str] = GL_BACKENDS) -> list[str]:
    """The Debian packages of ``backends`` that dpkg does not list as installed (all of them without dpkg)."""
    wanted = [pkg for b in backends for pkg in GL_PACKAGES.get(b, ())]
    missing = []
    for pkg in wanted:
        try:
            done = subprocess.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
        except OSError:
            return wanted
        if "install ok installed" not in done.stdout:
            missing.append(pkg)
    return missing


def choose_gl(candidates: Sequence[str] = GL_BACKENDS) -> str:
    """Choose the off-screen OpenGL backend for this process and set ``MUJOCO_GL``.

    A ``MUJOCO_GL`` already in the environment is the only candidate. Each is
    probed in a subprocess (:func:`probe_gl`); the first that renders is set.
    The choice is made once per process.

    Returns:
      ``"<backend> (<OpenGL renderer>)"``, e.g. ``"egl (llvmpipe (LLVM 15.0.6, 256 bits))"``.

    Raises:
      GLUnavailable: no candidate renders, or MuJoCo was already imported with
        another backend; the message names the Debian packages to install.
    """
    global _GL_CHOSEN
    if _GL_CHOSEN is not None:
        return _GL_CHOSEN
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    if "mujoco" in sys.modules:
        if requested not in GL_BACKENDS:
            raise GLUnavailable(
                f"mujoco was imported before an off-screen backend was chosen (MUJOCO_GL={requested!r}); "
                "set MUJOCO_GL=egl (or osmesa) before importing mujoco, or run python -m dragon_mj.render")
        candidates = (requested,)
    elif requested:
        candidates = (requested,)
    failures = []
    for backend in candidates:
        ok, detail = probe_gl(backend)
        if ok:
            os.environ["MUJOCO_GL"] = backend
            os.environ["PYOPENGL_PLATFORM"] = backend
            _GL_CHOSEN = f"{backend} ({detail})"
            return _GL_CHOSEN
        failures.append(f"{backend}: {detail}")
    missing = missing_gl_packages()
    fix = (f"install the Debian packages {' '.join(missing)} (bash scripts/install-system-deps.sh)" if missing
           else f"the Debian packages {' '.join(p for b in GL_BACKENDS for p in GL_PACKAGES[b])} are installed, "
                "so check the GPU driver or unset MUJOCO_GL")
    raise GLUnavailable(f"no off-screen OpenGL ({'; '.join(failures)}); {fix}")


# ---------------------------------------------------------------------------
# The staged model


def load_staged_model(model_path: Path, width: int, height: int, stage_path: Path = STAGE_PATH,
                      disc_radius_m: float | None = None) -> "mujoco.MjModel":
    """Compile the dragon at ``model_path`` on the stage at ``stage_path``.

    A wrapper MJCF includes the dragon, then the stage; the off-screen buffer
    is sized to the frame (pixels).

    Args:
      disc_radius_m: radius (m) of the turn-around space, drawn as a flat disc
        on the floor round the spiral centre; None draws none.

    Raises:
      RenderError: a file is missing or the pair does not compile.
    """
    import mujoco

    for path, what in ((model_path, "model"), (stage_path, "stage")):
        if not Path(path).is_file():
            raise RenderError(f"{what} file not found: {path}")
    wrapper = (f'<mujoco model="bench_dragon_on_stage">'
               f'<include file={quoteattr(str(Path(model_path).resolve()))}/>'
               f'<include file={quoteattr(str(Path(stage_path).resolve()))}/></mujoco>')
    try:
        spec = mujoco.MjSpec.from_string(wrapper)
        spec.visual.global_.offwidth = max(width, spec.visual.global_.offwidth)
        spec.visual.global_.offheight = max(height, spec.visual.global_.offheight)
        if disc_radius_m is not None:
            _add_disc(spec, disc_radius_m)
        return spec.compile()
    except ValueError as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else "cannot be compiled"
        raise RenderError(f"model {model_path} on stage {stage_path}: {first}") from None


def _add_disc(spec: "mujoco.MjSpec", radius_m: float) -> None:
    """Add the turn-around space as a flat disc (m) on the floor, centred on the spiral centre.

    A mesh prism with DISC_SIDES sides: a cylinder geom would get the stage's
    12 render slices and look like a dodecagon.
    """
    import mujoco

    angle = np.linspace(0.0, 2 * np.pi, DISC_SIDES, endpoint=False)
    ring = np.column_stack((radius_m * np.cos(angle), radius_m * np.sin(angle)))
    vertices = np.vstack([np.column_stack((ring, np.full(DISC_SIDES, z))) for z in (0.0, 2 * DISC_HALF_THICKNESS_M)])
    spec.add_mesh(name="stage_turn_disc_mesh", uservert=vertices.ravel().tolist())
    spec.worldbody.add_geom(name="stage_turn_disc", type=mujoco.mjtGeom.mjGEOM_MESH, meshname="stage_turn_disc_mesh",
                            rgba=DISC_RGBA, contype=0, conaffinity=0, group=0)


# ---------------------------------------------------------------------------
# Motion of the scenes


@dataclasses.dataclass(frozen=True)
class Termination:
    """The first contact shown on the coil clip: ``time_s`` (s) and the 1-based bench pair (head = 1)."""

    time_s: float
    benches: tuple[int, int]


def scene_motion(scene: str, geometry, scenario: Scenario):
    """The motion of ``scene``: an object with ``states(times_s) -> ChainState`` and ``.path``.

    Raises:
      RenderError: the turn scene before ``dragon_mj.turn`` exists.
    """
    if scene == "coil":
        from .coil import CoilIn
        return CoilIn(geometry, scenario)
    if missing_scene_module("turn"):
        raise RenderError("the turn scene needs dragon_mj.turn.TurnMotion (question 4), "
                          "which this checkout does not have yet")
    from .turn import TurnMotion

    return TurnMotion(geometry, scenario)


def find_first_contact(model_path: Path, scenario: Scenario) -> Termination | None:
    """The coil-in's termination (question 2), or None when there is none or the search is absent.

    Runs ``dragon_mj.search.termination.find_termination`` on the bare dragon
    model (not the staged one), as the search expects; its
    ``NoTerminationError`` (the head reaches the centre first) gives None.
    """
    if missing_scene_module("coil"):
        return None
    from .search import termination as search
    from .sim import DragonSim

    no_termination = getattr(search, "NoTerminationError", ())
    try:
        found = search.find_termination(DragonSim.from_xml_path(model_path), scenario)
    except no_termination:
        return None
    if found is None:
        return None
    first, second = (int(b) for b in found.benches)
    return Termination(float(found.time_s), (first, second))


def default_start(scene: str, scenario: Scenario) -> float:
    """The scene's default first frame time (s): coil 0 s, turn the start of the question-4 range."""
    return 0.0 if scene == "coil" else scenario.q4_start_s


def default_end(scene: str, scenario: Scenario, termination: Termination | None) -> float:
    """The scene's default end (s): coil the termination time, turn the end of the question-4 range.

    Raises:
      RenderError: the coil's default end while the termination search is absent.
    """
    if scene == "turn":
        return scenario.q4_end_s
    if termination is None:
        why = ("dragon_mj.search.termination is not in this checkout yet" if missing_scene_module("coil")
               else "no two benches touch before the head reaches the spiral centre")
        raise RenderError(f"the coil clip ends at the termination time by default, and {why}; pass --end S")
    return termination.time_s


def bench_speed_ratios(speed_mps: np.ndarray) -> np.ndarray:
    """Each bench's speed over the head's, shape (benches, T), from handle speeds (m/s, shape (H, T)).

    A bench's speed is the mean of its two handles' speeds; the head's is its
    front handle's (handle 0). The problem's speeds are handle speeds; the
    board centre, on the chord inside the curve, would be slower by the cosine
    of half the bench's turn and colour the curvature rather than the speed.
    """
    speed_mps = np.asarray(speed_mps, dtype=float)
    return 0.5 * (speed_mps[:-1] + speed_mps[1:]) / speed_mps[:1]


# ---------------------------------------------------------------------------
# Colours


def speed_ratio_to_unit(ratio: np.ndarray) -> np.ndarray:
    """Position t in [-1, 1] of speed ratios on the colour map (see SPEED_RATIO_* above)."""
    d = np.asarray(ratio, dtype=float) - 1.0
    t = np.sign(d) * np.log10(1.0 + np.abs(d) / SPEED_RATIO_LINEAR_WIDTH)
    return np.clip(t / math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH), -1.0, 1.0)


def speed_colors(ratio: np.ndarray) -> np.ndarray:
    """RGBA in [0, 1] of speed ratios (bench speed / head speed), shape ``ratio.shape + (4,)``."""
    t = speed_ratio_to_unit(ratio)
    stops = np.array([s for s, _ in SPEED_COLOR_STOPS])
    colors = np.array([c for _, c in SPEED_COLOR_STOPS])
    rgb = np.stack([np.interp(t, stops, colors[:, k]) for k in range(3)], axis=-1)
    return np.concatenate((rgb, np.ones(rgb.shape[:-1] + (1,))), axis=-1)


# ---------------------------------------------------------------------------
# Cameras


def frame_top_camera(model: "mujoco.MjModel", xy_m: np.ndarray, half_width_m: float, aspect: float,
                     look_height_m: float) -> None:
    """Move the ``top`` camera over the box of every handle in ``xy_m`` (m, shape (..., 2)).

    The camera keeps the stage's orientation (straight down); its height is the
    lowest that shows the box plus the board half width and TOP_MARGIN on every side.
    """
    cam = model.camera("top")
    points = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    half = (hi - lo) / 2 + half_width_m
    half *= 1.0 + TOP_MARGIN
    tan_half_fovy = math.tan(math.radians(float(cam.fovy[0])) / 2)
    distance = max(half[1], half[0] / aspect, 1.0) / tan_half_fovy
    cam.pos[:] = (centre[0], centre[1], look_height_m + distance)


def place_chase_rig(model: "mujoco.MjModel", data: "mujoco.MjData", xy_m: np.ndarray) -> None:
    """Put the chase rig on the head's front handle, turned to the head's heading (xy_m: handles (H, 2), m)."""
    mocap = int(model.body_mocapid[model.body(CHASE_RIG).id])
    heading = xy_m[0] - xy_m[1]
    yaw = math.atan2(heading[1], heading[0])
    data.mocap_pos[mocap] = (xy_m[0, 0], xy_m[0, 1], 0.0)
    data.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def project(model: "mujoco.MjModel", data: "mujoco.MjData", camera: str, points_m: np.ndarray,
            width: int, height: int) -> np.ndarray:
    """Pixel coordinates (column, row) of world points (m, shape (N, 3)) in ``camera``'s image.

    Uses the camera pose MuJoCo computed (``cam_xpos``, ``cam_xmat``, after
    ``mj_camlight``) and its vertical field of view; rows grow downward.
    Points behind the camera get NaN.
    """
    cam = model.camera(camera).id
    rot = data.cam_xmat[cam].reshape(3, 3)  # columns: camera x (right), y (up), z (backward)
    local = (np.asarray(points_m, dtype=float) - data.cam_xpos[cam]) @ rot
    depth = -local[:, 2]
    focal = (height / 2) / math.tan(math.radians(float(model.cam_fovy[cam])) / 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        col = width / 2 + focal * local[:, 0] / depth
        row = height / 2 - focal * local[:, 1] / depth
    out = np.column_stack((col, row))
    out[depth <= 0] = np.nan
    return out


# ---------------------------------------------------------------------------
# Overlay: text and legend drawn into the frame (Pillow, which mediapy depends on)


class Overlay:
    """Draws the caption, the speed legend and the collision rings onto frames.

    Args:
      width, height: frame size (pixels); text and legend scale with the height.
    """

    def __init__(self, width: int, height: int):
        from PIL import ImageFont

        self.width, self.height = width, height
        self.font_px = max(9, round(height / 34))
        self.small_px = max(8, round(height / 44))
        try:
            self.font = ImageFont.load_default(size=self.font_px)
            self.small = ImageFont.load_default(size=self.small_px)
        except TypeError:  # Pillow without FreeType: the fixed bitmap font
            self.font = self.small = ImageFont.load_default()
        self.legend, self.legend_xy = self._legend()

    def _legend(self):
        """The legend as an RGBA image and its top-left position (right edge, vertically centred)."""
        from PIL import Image, ImageDraw

        pad = max(3, self.small_px // 2)
        bar_w = max(4, self.height // 45)
        bar_h = max(24, int(self.height * 0.5))
        labels = [f"{x:g}" for x in LEGEND_TICKS]
        probe = ImageDraw.Draw(Image.new("RGBA", (1, 1)))
        label_w = max(probe.textlength(s, font=self.small) for s in labels)
        titles = ("speed /", "head speed")
        title_w = max(probe.textlength(s, font=self.small) for s in titles)
        title_h = 2 * (self.small_px + 2)
        w = int(max(bar_w + pad + label_w, title_w) + 2 * pad + 1)
        h = int(title_h + bar_h + self.small_px + 2 * pad)
        img = Image.new("RGBA", (w, h), (0, 0, 0, 150))
        draw = ImageDraw.Draw(img)
        for k, s in enumerate(titles):
            draw.text((pad, pad + k * (self.small_px + 2)), s, font=self.small, fill=(255, 255, 255, 255))
        x0, y0 = pad, pad + title_h + self.small_px // 2
        # The bar, top = fastest (t = 1), bottom = slowest (t = -1).
        t = np.linspace(1.0, -1.0, bar_h)
        ratio = _unit_to_speed_ratio(t)
        rgb = (speed_colors(ratio)[:, :3] * 255).astype(np.uint8)
        column = np.repeat(rgb[:, None, :], bar_w, axis=1)
        bar = Image.fromarray(np.dstack((column, np.full(column.shape[:2], 255, np.uint8))), "RGBA")
        img.paste(bar, (x0, y0))

        def y_of(x):
            return y0 + (1.0 - float(speed_ratio_to_unit(x))) / 2.0 * (bar_h - 1)

        for x in LEGEND_MINOR_TICKS:
            draw.line([(x0 + bar_w, y_of(x)), (x0 + bar_w + pad // 2 + 1, y_of(x))], fill=(255, 255, 255, 255))
        for x, s in zip(LEGEND_TICKS, labels):
            y = y_of(x)
            draw.line([(x0 + bar_w, y), (x0 + bar_w + pad, y)], fill=(255, 255, 255, 255))
            draw.text((x0 + bar_w + pad + 1, y), s, font=self.small, fill=(255, 255, 255, 255), anchor="lm")
        xy = (self.width - w - pad, max(0, (self.height - h) // 2))
        return img, xy

    def draw(self, pixels: np.ndarray, lines: Sequence[tuple[str, tuple[int, int, int]]],
             rings_px: np.ndarray | None = None, ring_radius_px: float = 0.0,
             labels: Sequence[tuple[str, np.ndarray]] = ()) -> np.ndarray:
        """The frame with ``lines`` (text, RGB) top left, the legend, rings round ``rings_px`` ((N, 2)),
        and each label (text, (column, row)) beside its point."""
        from PIL import Image, ImageDraw

        img = Image.fromarray(pixels)
        img.paste(self.legend, self.legend_xy, self.legend)
        draw = ImageDraw.Draw(img)
        stroke = max(1, self.font_px // 10)
        if rings_px is not None:
            r = max(ring_radius_px, 4.0)
            for col, row in rings_px:
                if np.isfinite(col) and np.isfinite(row):
                    draw.ellipse([col - r, row - r, col + r, row + r], outline=COLLISION_TEXT_RGB,
                                 width=max(1, stroke + 1))
        for text, (col, row) in labels:
            if np.isfinite(col) and np.isfinite(row):
                draw.text((col + self.small_px // 2, row - self.small_px // 2), text, font=self.small,
                          fill=(255, 255, 255), stroke_width=stroke, stroke_fill=(0, 0, 0), anchor="ld")
        x, y = self.font_px // 2, self.font_px // 3
        for text, color in lines:
            draw.text((x, y), text, font=self.font, fill=color, stroke_width=stroke, stroke_fill=(0, 0, 0))
            y += round(self.font_px * 1.25)
        return np.asarray(img)


def _unit_to_speed_ratio(t: np.ndarray) -> np.ndarray:
    """Inverse of :func:`speed_ratio_to_unit` on [-1, 1]."""
    t = np.asarray(t, dtype=float)
    scale = math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH)
    return 1.0 + np.sign(t) * SPEED_RATIO_LINEAR_WIDTH * (10.0 ** (np.abs(t) * scale) - 1.0)


# ---------------------------------------------------------------------------
# Progress


class Progress:
    """A progress bar on stderr: redrawn in place on a terminal, a line per quarter otherwise."""

    def __init__(self, total: int, label: str, enabled: bool = True, stream=None):
        self.total, self.label, self.enabled = max(total, 1), label, enabled
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.start = time.perf_counter()
        self._last_draw = -1.0
        self._last_quarter = -1

    def update(self, done: int) -> None:
        """Report ``done`` frames of ``total``."""
        if not self.enabled:
            return
        now = time.perf_counter()
        rate = done / max(now - self.start, 1e-9)
        if self.tty:
            if done < self.total and now - self._last_draw < 0.1:
                return
            self._last_draw = now
            filled = int(30 * done / self.total)
            self.stream.write(f"\r{self.label} [{'#' * filled}{'.' * (30 - filled)}] {done}/{self.total} frames "
                              f"{rate:5.1f} fps")
            self.stream.flush()
        else:
            quarter = 4 * done // self.total
            if quarter > self._last_quarter:
                self._last_quarter = quarter
                self.stream.write(f"{self.label}: {done}/{self.total} frames {rate:.1f} fps\n")
                self.stream.flush()

    def close(self) -> None:
        """End the bar's line."""
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


# ---------------------------------------------------------------------------
# The clip


class _Stager:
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
    _stager: _Stager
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

    from .model import default_model_path
    from .sim import DragonSim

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
    stager = _Stager(sim, state, termination, spec.scene, disc)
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
    wall_s, render_s, encode_s = _encode(spec, out, len(clip.times_s), hold, clip.frame, clip.model, progress)
    return ClipResult(out, len(clip.times_s) + hold, clip.times_s, spec.width, spec.height, clip.backend, wall_s,
                      render_s, encode_s, len(clip.times_s) / wall_s,
                      clip.termination.time_s if clip.termination is not None else None)


def scene_option() -> "mujoco.MjvOption":
    """MuJoCo's default visual options (geom groups 0-2: boards of group 3 hidden), with no sites.

    The handle sites lie inside the handle cylinders; drawing them costs a
    sphere each (447 of them) and shows nothing.
    """
    import mujoco

    option = mujoco.MjvOption()
    option.sitegroup[:] = 0
    return option


def _encode(spec: ClipSpec, out: Path, count: int, hold: int, make_frame, model, progress: bool):
    """Render ``count`` frames (the last held ``hold`` more) into ``out`` through a temporary file.

    Returns:
      (seconds in the loop, in the renderer, handing frames to the encoder).
    """
    import imageio_ffmpeg
    import mediapy
    import mujoco

    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=".part.mp4")
    os.close(fd)
    tmp = Path(tmp_name)
    bar = Progress(count, f"{spec.scene}/{spec.camera}", enabled=progress)
    render_s = encode_s = 0.0
    try:
        start = time.perf_counter()
        with mujoco.Renderer(model, spec.height, spec.width) as renderer, \
                mediapy.VideoWriter(tmp, (spec.height, spec.width), fps=spec.fps, crf=VIDEO_CRF,
                                     ffmpeg_args=["-preset", VIDEO_PRESET]) as writer:
            frame = None
            for k in range(count):
                frame, seconds = make_frame(renderer, k)
                render_s += seconds
                t0 = time.perf_counter()
                writer.add_image(frame)
                encode_s += time.perf_counter() - t0
                bar.update(k + 1)
            for _ in range(hold):
                writer.add_image(frame)
        wall_s = time.perf_counter() - start
        bar.close()
        _chmod_as_new_file(tmp)
        os.replace(tmp, out)
    except BaseException as err:
        bar.close()
        tmp.unlink(missing_ok=True)
        if isinstance(err.__context__, KeyboardInterrupt) and not isinstance(err, KeyboardInterrupt):
            raise KeyboardInterrupt from None  # Ctrl-C stopped ffmpeg too, whose close then failed
        if isinstance(err, RuntimeError) and str(err).startswith("Error writing"):
            raise EncodeError(f"ffmpeg could not write {out}: {str(err).split(':', 2)[-1].strip() or 'no reason given'}"
                              ) from None
        raise
    return wall_s, render_s, encode_s


def _chmod_as_new_file(path: Path) -> None:
    """Give ``path`` the mode a newly created file gets (mkstemp makes it 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)


# ---------------------------------------------------------------------------
# Default clips (for the batch command)


def default_clip_specs(out_dir: Path | None = None, fps: float = DEFAULT_FPS, speedup: float = DEFAULT_SPEEDUP,
                       width: int = DEFAULT_WIDTH, height: int = DEFAULT_HEIGHT,
                       cameras: Sequence[str] = ("top",)) -> list[ClipSpec]:
    """The default clips: the coil-in from 0 s to the termination (last frame held), the turn -100..100 s."""
    out_dir = Path(out_dir) if out_dir is not None else DEFAULT_OUT_DIR
    specs = []
    for scene in SCENES:
        for camera in cameras:
            specs.append(ClipSpec(scene=scene, fps=fps, speedup=speedup, width=width, height=height,
                                  camera=camera, out=out_dir / f"{scene}_{camera}.mp4",
                                  hold_s=DEFAULT_HOLD_S if scene == "coil" else 0.0))
    return specs


def default_clips(model_path: Path | None = None, out_dir: Path | None = None, scenario: Scenario | None = None,
                  progress: bool = True, **kwargs) -> list[Path]:
    """Render the default clips (:func:`default_clip_specs`, whose keywords ``kwargs`` takes); return the MP4s.

    A clip whose module is not in this checkout yet (the coil's termination
    search, the turn's motion) is skipped with a line on stderr. Renders in
    this process when the GL backend can still be chosen here; when MuJoCo was
    already imported without an off-screen backend (the batch command imports
    it first), each clip runs as ``python -m dragon_mj.render`` in a subprocess.

    Raises:
      RenderError, GLUnavailable: as :func:`render_clip`, for the first clip that fails.
    """
    specs = default_clip_specs(out_dir, **kwargs)
    in_process = "mujoco" not in sys.modules or os.environ.get("MUJOCO_GL", "").strip().lower() in GL_BACKENDS
    written = []
    for spec in specs:
        missing = missing_scene_module(spec.scene)
        if missing:
            print(f"render: skipped the {spec.scene} clip: {missing} is not in this checkout yet", file=sys.stderr)
            continue
        if in_process:
            result = render_clip(spec, model_path, scenario, progress)
            print(_summary(result), file=sys.stderr)
            written.append(result.path)
        else:
            written.append(_render_in_subprocess(spec, model_path, scenario or Scenario(), progress))
    return written


def missing_scene_module(scene: str) -> str | None:
    """The module a scene's default clip needs and this checkout lacks, or None."""
    import importlib.util

    needed = {"coil": "dragon_mj.search.termination", "turn": "dragon_mj.turn"}[scene]
    try:
        found = importlib.util.find_spec(needed) is not None
    except ImportError:
        found = False
    return None if found else needed


def _render_in_subprocess(spec: ClipSpec, model_path: Path | None, scenario: Scenario, progress: bool) -> Path:
    """Run one clip as ``python -m dragon_mj.render`` (stderr passes through); return its MP4."""
    argv = [sys.executable, "-m", "dragon_mj.render", *clip_argv(spec, model_path, scenario)]
    if not progress:
        argv.append("--no-progress")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    done = subprocess.run(argv, env=env, stdout=subprocess.PIPE, text=True)
    if done.returncode == EXIT_CANNOT_RENDER:
        raise GLUnavailable(f"python -m dragon_mj.render failed for the {spec.scene} clip (see above)")
    if done.returncode != 0:
        raise RenderError(f"python -m dragon_mj.render failed for the {spec.scene} clip (see above)")
    sys.stderr.write(done.stdout)
    return spec.out_path()


def clip_argv(spec: ClipSpec, model_path: Path | None, scenario: Scenario) -> list[str]:
    """The command-line flags that ask for ``spec`` on ``model_path`` with ``scenario``."""
    argv = ["--scene", spec.scene, "--camera", spec.camera, "--fps", repr(spec.fps), "--speedup",
            repr(spec.speedup), "--width", str(spec.width), "--height", str(spec.height),
            "--out", str(spec.out_path()), "--hold", repr(spec.hold_s)]
    if model_path is not None:
        argv += ["--model", str(model_path)]
    for flag, value in (("--start", spec.start_s), ("--end", spec.end_s)):
        if value is not None:
            argv += [flag, repr(value)]
    return argv + scenario_argv(scenario)


# ---------------------------------------------------------------------------
# Command line

def _parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="python -m dragon_mj.render",
                description="Render the bench dragon's coil-in or turn-around to an MP4, off-screen "
                            "(EGL, else OSMesa).")
    p.add_argument("--model", type=Path, default=None, help="dragon MJCF model (default: models/bench_dragon.xml)")
    p.add_argument("--scene", choices=SCENES, default="coil", help="coil (questions 1-2) or turn (question 4)")
    p.add_argument("--start", type=float, default=None,
                   help="first frame's simulation time, s (default: coil 0, turn -100)")
    p.add_argument("--end", type=float, default=None,
                   help="end of the clip, s, not itself a frame (default: coil the termination time, turn 100)")
    p.add_argument("--fps", type=float, default=DEFAULT_FPS, help="video frames per second (%(default)g)")
    p.add_argument("--speedup", type=float, default=DEFAULT_SPEEDUP,
                   help="simulation seconds per video second (%(default)g)")
    p.add_argument("--width", type=int, default=DEFAULT_WIDTH, help="frame width, pixels, even (%(default)s)")
    p.add_argument("--height", type=int, default=DEFAULT_HEIGHT, help="frame height, pixels, even (%(default)s)")
    p.add_argument("--camera", choices=CAMERAS, default="top", help="top (whole dragon) or chase (follows the head)")
    p.add_argument("--out", type=Path, default=None, help="output MP4 (default: render/<scene>_<camera>.mp4)")
    p.add_argument("--hold", type=float, default=0.0, help="seconds of video to hold the last frame (%(default)g)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_scenario_flags(p)
    return p


def _summary(result: ClipResult) -> str:
    """The line printed when a clip is written."""
    return (f"wrote {result.path}: {result.frames} frames of {result.width}x{result.height}, "
            f"t = {result.times_s[0]:.2f} .. {result.times_s[-1]:.2f} s; "
            f"{result.frames_per_s:.1f} frames/s ({len(result.times_s)} frames in {result.wall_s:.2f} s, "
            f"of which renderer {result.render_s:.2f} s, encoder {result.encode_s:.2f} s) via {result.backend}")


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    spec = ClipSpec(scene=args.scene, start_s=args.start, end_s=args.end, fps=args.fps, speedup=args.speedup,
                    width=args.width, height=args.height, camera=args.camera, out=args.out, hold_s=args.hold)
    try:
        scenario = scenario_from_args(args)
        result = render_clip(spec, args.model, scenario, progress=not args.no_progress)
    except (GLUnavailable, EncodeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_CANNOT_RENDER
    except KeyboardInterrupt:
        print("\nerror: interrupted; no file written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except (DragonError, OSError) as err:  # bad input: the model, the scenario, the flags, the times
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(_summary(result))
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
