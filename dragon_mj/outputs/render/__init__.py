"""Off-screen MP4 renders of the coiling and the turn-around.

``python -m dragon_mj.render --help`` for the command line; :func:`render_clip`
(one clip of a :class:`ClipSpec`) and :func:`default_clips` (those of
``python -m dragon_mj.run --render``) for Python; ``python -m dragon_mj.view``
for the same picture, interactive, in MuJoCo's viewer.

The picture: the dragon on the stage of ``render/stage.xml`` (floor, lights,
the ``top`` and ``chase`` cameras), every bench coloured by its speed relative
to the head's on a scale fitted to the clip (legend on the frame), the head
and the tail in colours of their own, the time and the head's speed written on
the frame, and, from the first contact of the coil-in on (question 2), the
touching pair red, ringed, with a zoomed inset of the contact.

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
- :mod:`.staged_model`: compiling the dragon on the stage (looks sized from the boards, the turn disc).
- :mod:`.cameras`: the ``top`` camera's track, the ``chase`` rig, the inset's camera, projecting points.
- :mod:`.colors`: the speed scale fitted to a clip; head, tail and contact colours.
- :mod:`.overlay`: caption, legend, labels, rings and the inset, drawn with Pillow.
- :mod:`.scenes`: the scenes' motion and the coil-in's first contact.
- :mod:`.spec`: the clip request :class:`ClipSpec` and its frame times.
- :mod:`.poser`: posing the dragon frame by frame.
- :mod:`.encode`: the frame loop (render here, overlay and encode on a worker thread), atomically to an MP4.
- :mod:`.clip`: :func:`prepare_clip` and :func:`render_clip`.
- :mod:`.batch_clips`: the clips of ``python -m dragon_mj.run --render``.
- :mod:`.command`: the command line (flags, :func:`main`, exit statuses).
- :mod:`.timing`: ``python -m dragon_mj.benchmark --render``, where a frame's time goes (figures only).
"""
