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
``MUJOCO_GL`` when it is first imported, so this package imports MuJoCo only
inside functions): EGL first (a GPU where there is one, else Mesa's llvmpipe
on the CPU), then OSMesa; each is tried in a subprocess first. The MP4 is
written by mediapy through imageio-ffmpeg's ffmpeg, to a temporary file that
is renamed into place only when complete.

Modules, one job each:

- :mod:`.locations`: the checkout, the stage MJCF, the default output folder.
- :mod:`.errors`: :class:`RenderError` (bad input).
- :mod:`.gl`: choosing the EGL/OSMesa backend; :class:`GLUnavailable`.
- :mod:`.stage`: compiling the dragon on the stage, with the turn-around disc.
- :mod:`.cameras`: the ``top`` framing, the ``chase`` rig, projecting points to pixels.
- :mod:`.colors`: the speed-ratio colour map.
- :mod:`.overlay`: captions, legend and collision rings drawn with Pillow.
- :mod:`.scenes`: the scenes' motion and the coil-in's first contact.
- :mod:`.spec`: the clip request :class:`ClipSpec` and its frame times.
- :mod:`.stager`: posing the dragon frame by frame.
- :mod:`.progress`: the progress bar.
- :mod:`.encode`: frames to an MP4, atomically; :class:`EncodeError`.
- :mod:`.clip`: :func:`prepare_clip` and :func:`render_clip`.
- :mod:`.clips`: the default clips of ``python -m dragon_mj.run --render``.
- :mod:`.command`: the command line (flags, :func:`main`, exit statuses).
"""

from __future__ import annotations

from ..scenario import Scenario
from .cameras import CAMERAS, CHASE_RIG, frame_top_camera, place_chase_rig, project, scene_option
from .clip import Clip, ClipResult, prepare_clip, render_clip
from .clips import DEFAULT_HOLD_S, default_clip_specs, default_clips
from .colors import (COLLISION_RGBA, SPEED_COLOR_STOPS, bench_speed_ratios, speed_colors, speed_ratio_to_unit,
                     unit_to_speed_ratio)
from .command import EXIT_CANNOT_RENDER, EXIT_INTERRUPTED, EXIT_OK, build_parser, clip_argv, main
from .encode import EncodeError
from .errors import RenderError
from .gl import GL_BACKENDS, GLUnavailable, choose_gl, missing_gl_packages, probe_gl
from .locations import DEFAULT_OUT_DIR, REPO, STAGE_PATH
from .overlay import Overlay
from .scenes import SCENES, find_first_contact, scene_motion
from .spec import DEFAULT_FPS, DEFAULT_HEIGHT, DEFAULT_SPEEDUP, DEFAULT_WIDTH, ClipSpec, frame_times
from .stage import load_staged_model

__all__ = [
    "CAMERAS", "CHASE_RIG", "COLLISION_RGBA", "DEFAULT_FPS", "DEFAULT_HEIGHT", "DEFAULT_HOLD_S", "DEFAULT_OUT_DIR",
    "DEFAULT_SPEEDUP", "DEFAULT_WIDTH", "EXIT_CANNOT_RENDER", "EXIT_INTERRUPTED", "EXIT_OK", "GL_BACKENDS", "REPO",
    "SCENES", "SPEED_COLOR_STOPS", "STAGE_PATH", "Clip", "ClipResult", "ClipSpec", "EncodeError", "GLUnavailable",
    "Overlay", "RenderError", "Scenario", "Termination", "bench_speed_ratios", "build_parser", "choose_gl",
    "clip_argv", "default_clip_specs", "default_clips", "find_first_contact", "frame_times", "frame_top_camera",
    "load_staged_model", "main", "missing_gl_packages", "place_chase_rig", "prepare_clip", "probe_gl", "project",
    "render_clip", "scene_motion", "scene_option", "speed_colors", "speed_ratio_to_unit", "unit_to_speed_ratio",
]


def __getattr__(name: str):
    """``Termination`` (:class:`dragon_mj.search.termination.Termination`), imported on first use: importing
    it imports MuJoCo, which must wait until the GL backend is chosen."""
    if name == "Termination":
        from ..search.termination import Termination

        return Termination
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
