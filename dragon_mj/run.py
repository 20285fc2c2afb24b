"""``python -m dragon_mj.run``: see :mod:`dragon_mj.cli.run`."""

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.prepare("no result written")
    from dragon_mj.cli.run import main
    startup.finish(main())
