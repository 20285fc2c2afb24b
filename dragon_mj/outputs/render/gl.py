"""Choosing the off-screen OpenGL backend: EGL, else OSMesa, each probed in a subprocess; and one setting of
MuJoCo's GL context that a CPU renderer pays for (:func:`sample_textures_without_mipmaps`).

MuJoCo reads ``MUJOCO_GL`` when it is first imported, so the choice must come
before the process's first ``import mujoco``; this module never imports it at
its top.
"""

from __future__ import annotations

import os
import subprocess
import sys
from typing import Sequence

# Off-screen OpenGL backends in the order tried, and the Debian packages each needs; "glx" is the on-screen GL
# of MuJoCo's viewer (python -m dragon_mj.view, GLFW on X11). scripts/install-system-deps.sh reads this
# mapping from this file (keep it a literal); the packages of GL_OPTIONAL_BACKENDS it installs where the release has them.
GL_BACKENDS = ("egl", "osmesa")
GL_PACKAGES = {
    "egl": ("libegl1", "libopengl0", "libegl-mesa0", "libgl1-mesa-dri"),
    "osmesa": ("libosmesa6",),
    "glx": ("libgl1", "libglx-mesa0"),
}
GL_OPTIONAL_BACKENDS = ("osmesa",)
GL_PROBE_TIMEOUT_S = 120.0


class GLUnavailable(RuntimeError):
    """No off-screen OpenGL backend can start here; the message names the missing Debian packages."""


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
    """Try one off-screen backend in a subprocess (at most GL_PROBE_TIMEOUT_S seconds).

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


def mjr_context(renderer):
    """The ``MjrContext`` of a ``mujoco.Renderer`` (which keeps it as ``_mjr_context``), or None where this
    MuJoCo's Renderer keeps it otherwise."""
    return getattr(renderer, "_mjr_context", None)


def sample_textures_without_mipmaps(renderer) -> int:
    """Make ``renderer`` (a ``mujoco.Renderer``, its GL context current) sample its 2D textures bilinearly from
    the full-size image, not trilinearly between mipmap levels, which is MuJoCo's setting.

    For the stage's floor seen from straight above, the texture is magnified
    (a check is more pixels than texels), where both settings take the same
    bilinear sample: the frames are the same to the pixel (or one level of
    one channel where a far top view shrinks it a little), and Mesa's
    llvmpipe draws the floor a third faster (its mipmapped path works out a
    level of detail for every pixel). A slanted view (the chase camera) keeps
    the mipmaps: without them the far checks alias.

    Returns how many textures were changed (0 when this MuJoCo's ``Renderer``
    does not expose its ``MjrContext`` as ``_mjr_context``: the frames are
    then drawn with MuJoCo's setting).
    """
    import mujoco
    from OpenGL import GL

    context = mjr_context(renderer)
    if context is None:
        return 0
    changed = 0
    for k in range(context.ntexture):
        if context.textureType[k] == mujoco.mjtTexture.mjTEXTURE_2D:
            GL.glBindTexture(GL.GL_TEXTURE_2D, int(context.texture[k]))
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
            changed += 1
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    return changed
