"""``python -m dragon_mj.benchmark``: see :mod:`dragon_mj.cli.benchmark`.

``--render [render flags]`` (:mod:`dragon_mj.cli.render_timing`) and ``--sweep``
(:mod:`dragon_mj.cli.sweep_timing`) time a render and a sweep instead.
"""

import sys

from dragon_mj.cli import startup


def _load_main():
    """The ``main`` of the timing that ``sys.argv`` asks for (its ``--render`` or ``--sweep`` taken out)."""
    subject = sys.argv.pop(1) if sys.argv[1:2] in (["--render"], ["--sweep"]) else None
    if subject == "--render":            # MuJoCo is imported once the render has chosen its GL backend
        from dragon_mj.cli.render_timing import main
        return main
    startup.import_mujoco_without_gl()
    if subject == "--sweep":
        from dragon_mj.cli.sweep_timing import main
    else:
        from dragon_mj.cli.benchmark import main
    return main


if __name__ == "__main__":
    startup.run_command(_load_main, "nothing written")
