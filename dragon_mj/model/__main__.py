"""``python -m dragon_mj.model``: see :mod:`dragon_mj.cli.model`."""

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.prepare("nothing written")
    from dragon_mj.cli.model import main
    startup.finish(main())
