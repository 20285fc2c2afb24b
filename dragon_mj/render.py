"""``python -m dragon_mj.render``: see :mod:`dragon_mj.cli.render`."""

from dragon_mj.cli import startup


def _load_main():
    """The command's ``main``, imported (MuJoCo once its GL backend is chosen)."""
    from dragon_mj.cli.render import main
    return main


if __name__ == "__main__":
    startup.run_command(_load_main, "no file written")
