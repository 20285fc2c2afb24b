"""``python -m dragon_mj.sweep``: see :mod:`dragon_mj.cli.sweep`."""

from dragon_mj.cli import startup

if __name__ == "__main__":
    startup.prepare("nothing written")
    from dragon_mj.cli.sweep import main
    startup.finish(main())
