"""Off-screen MP4 renders of the coiling and the turn-around (the picture and the modules: docs/outputs.md).

``python -m dragon_mj.render --help`` for the command line; :func:`render_clip`
(one clip of a :class:`ClipSpec`) and :func:`default_clips` (those of
``python -m dragon_mj.run --render``) for Python; ``python -m dragon_mj.view``
for the same picture, interactive, in MuJoCo's viewer.

The OpenGL backend is chosen once per process, before MuJoCo is first imported
(it reads ``MUJOCO_GL`` then), so this package imports MuJoCo only inside
functions: EGL first, then OSMesa. The MP4 is written through ffmpeg to a
temporary file renamed into place only when complete.
"""

