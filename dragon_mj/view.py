"""``python -m dragon_mj.view``: see :mod:`dragon_mj.cli.view`."""

from dragon_mj.cli import startup


def _load_main():
    """The command's ``main``, imported (MuJoCo once its GL backend is chosen)."""
    from dragon_mj.cli.view import main
    return main


if __name__ == "__main__":
    startup.run_command(_load_main, "nothing shown")
