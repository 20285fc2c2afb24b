"""``python -m dragon_mj.render``: see :mod:`dragon_mj.cli.render`."""

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.install("no file written")
    from dragon_mj.cli.render import main
    startup.finish(main())
