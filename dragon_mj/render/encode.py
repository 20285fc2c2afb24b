"""Encoding frames to an MP4 with mediapy through imageio-ffmpeg's ffmpeg, written atomically."""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING

from ..files import atomic_path
from .progress import Progress

if TYPE_CHECKING:
    from .spec import ClipSpec

# H.264 constant rate factor of the MP4 (lower is better; 18..23 is visually clean).
VIDEO_CRF = 20
# x264 speed preset: "veryfast" leaves the CPU to the renderer (on llvmpipe the
# two share the cores) for a slightly larger file than the default "medium".
VIDEO_PRESET = "veryfast"


class EncodeError(RuntimeError):
    """ffmpeg failed while writing the MP4 (a full disk, say); nothing was left at the output path."""


def encode_frames(spec: ClipSpec, out: Path, count: int, hold: int, make_frame, model, progress: bool):
    """Render ``count`` frames (the last held ``hold`` more) into the MP4 ``out`` through a temporary file.

    ``make_frame(renderer, k)`` gives frame ``k`` (RGB, (height, width, 3)) and the seconds it spent in
    the renderer. The temporary file is renamed to ``out`` only when complete, and removed on any failure.

    Returns:
      (seconds in the loop, in the renderer, handing frames to the encoder).
    """
    import imageio_ffmpeg
    import mediapy
    import mujoco

    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    bar = Progress(count, f"{spec.scene}/{spec.camera}", enabled=progress)
    render_s = encode_s = 0.0
    try:
        with atomic_path(out) as tmp:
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
    except BaseException as err:
        bar.close()
        if isinstance(err.__context__, KeyboardInterrupt) and not isinstance(err, KeyboardInterrupt):
            raise KeyboardInterrupt from None  # Ctrl-C stopped ffmpeg too, whose close then failed
        if isinstance(err, RuntimeError) and str(err).startswith("Error writing"):
            raise EncodeError(f"ffmpeg could not write {out}: {str(err).split(':', 2)[-1].strip() or 'no reason given'}"
                              ) from None
        raise
    return wall_s, render_s, encode_s
