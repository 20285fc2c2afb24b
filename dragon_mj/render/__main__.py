"""``python -m dragon_mj.render``: see :mod:`dragon_mj.render.command`."""

from .. import startup

if __name__ == "__main__":
    startup.install("no file written")       # a signal during the imports below: one line (dragon_mj.startup)

from .command import main  # noqa: E402 (after the signal handlers, on purpose)

if __name__ == "__main__":
    startup.finish(main())
