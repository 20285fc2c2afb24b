"""``python -m dragon_mj.benchmark``: see :mod:`dragon_mj.cli.benchmark`.

``--render [render flags]`` (:mod:`dragon_mj.cli.render_timing`) and ``--sweep``
(:mod:`dragon_mj.cli.sweep_timing`) time a render and a sweep instead.
"""

import sys

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.install("nothing written")
    subject = sys.argv.pop(1) if sys.argv[1:2] in (["--render"], ["--sweep"]) else None
    if subject == "--render":            # MuJoCo is imported once the render has chosen its GL backend
        from dragon_mj.cli.render_timing import main
    elif subject == "--sweep":
        startup.import_mujoco_without_gl()
        from dragon_mj.cli.sweep_timing import main
    else:
        startup.import_mujoco_without_gl()
        from dragon_mj.cli.benchmark import main
    startup.finish(main())
