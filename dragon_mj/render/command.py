"""The command line ``python -m dragon_mj.render``: its flags, both ways (parsed, and written for a
:class:`ClipSpec`), and :func:`main`.

Exit status: 0 on success, 2 on bad input (one line on stderr), 1 when this
machine cannot render (one line naming the missing Debian packages) or ffmpeg
fails, 130 when interrupted; on any failure no file is left at the output path.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

from ..cli import EXIT_BAD_INPUT, OneLineParser, add_scenario_flags, scenario_argv, scenario_from_args
from ..errors import DragonError
from ..scenario import Scenario
from .cameras import CAMERAS
from .clip import render_clip
from .encode import EncodeError
from .gl import GLUnavailable
from .scenes import SCENES
from .spec import DEFAULT_FPS, DEFAULT_HEIGHT, DEFAULT_SPEEDUP, DEFAULT_WIDTH, ClipSpec

EXIT_OK = 0
EXIT_CANNOT_RENDER = 1
EXIT_INTERRUPTED = 130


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


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m dragon_mj.render`` (its flags mirror :class:`ClipSpec` and the scenario's)."""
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


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command on ``argv`` (default: ``sys.argv[1:]``); return its exit status (EXIT_*)."""
    args = build_parser().parse_args(argv)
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
    print(result.summary_line())
    return EXIT_OK
