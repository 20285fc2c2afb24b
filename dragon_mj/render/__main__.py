"""``python -m dragon_mj.render``: see :mod:`dragon_mj.render.command`."""

from .. import startup
from .command import main

if __name__ == "__main__":
    startup.finish(main())
