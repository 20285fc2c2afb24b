"""`python -m dragon_mj.timing`: the earlier name of :mod:`dragon_mj.bench` (the timing figures)."""

from . import startup

if __name__ == "__main__":
    startup.prepare("nothing written")      # a signal during the imports below: one line (dragon_mj.startup)

from .bench import main  # noqa: E402 (after the signal handlers, on purpose)

if __name__ == "__main__":
    startup.finish(main())
