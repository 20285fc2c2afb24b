"""The default clips (the coil-in to its first contact, the turn-around), as ``python -m dragon_mj.run --render`` renders them."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Sequence

from dragon_mj.scenario import Scenario
from dragon_mj.outputs.render.clip import render_clip
from dragon_mj.outputs.render.argv import EXIT_CANNOT_RENDER, clip_argv
from dragon_mj.outputs.render.errors import RenderError
from dragon_mj.outputs.render.gl import GL_BACKENDS, GLUnavailable
from dragon_mj.outputs.render.locations import DEFAULT_OUT_DIR, REPO
from dragon_mj.outputs.render.scenes import SCENES
from dragon_mj.outputs.render.spec import DEFAULT_FPS, DEFAULT_HEIGHT, DEFAULT_SPEEDUP, DEFAULT_WIDTH, ClipSpec


def default_clip_specs(out_dir: Path | None = None, fps: float = DEFAULT_FPS, speedup: float = DEFAULT_SPEEDUP,
                       width: int = DEFAULT_WIDTH, height: int = DEFAULT_HEIGHT,
                       cameras: Sequence[str] = ("top",)) -> list[ClipSpec]:
    """The default clips: the coil-in from 0 s to the termination (its frame held), the turn -100..100 s."""
    out_dir = Path(out_dir) if out_dir is not None else DEFAULT_OUT_DIR
    specs = []
    for scene in SCENES:
        for camera in cameras:
            specs.append(ClipSpec(scene=scene, fps=fps, speedup=speedup, width=width, height=height,
                                  camera=camera, out=out_dir / f"{scene}_{camera}.mp4"))
    return specs


def default_clips(model_path: Path | None = None, out_dir: Path | None = None, scenario: Scenario | None = None,
                  progress: bool = True, **kwargs) -> list[Path]:
    """Render the default clips (:func:`default_clip_specs`, whose keywords ``kwargs`` takes); return the MP4s.

    Renders in this process when the GL backend can still be chosen here; when
    MuJoCo was already imported without an off-screen backend (the batch
    command imports it first), each clip runs as ``python -m dragon_mj.render``
    in a subprocess.

    Raises:
      RenderError, GLUnavailable: as :func:`render_clip`, for the first clip that fails.
    """
    specs = default_clip_specs(out_dir, **kwargs)
    in_process = "mujoco" not in sys.modules or os.environ.get("MUJOCO_GL", "").strip().lower() in GL_BACKENDS
    written = []
    for spec in specs:
        if in_process:
            result = render_clip(spec, model_path, scenario, progress)
            print(result.summary_line(), file=sys.stderr)
            written.append(result.path)
        else:
            written.append(_render_in_subprocess(spec, model_path, scenario or Scenario(), progress))
    return written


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
