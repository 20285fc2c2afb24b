"""``python -m dragon_mj.view``: see :mod:`dragon_mj.cli.view`."""

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.install("nothing shown")
    from dragon_mj.cli.view import main
    startup.finish(main())
