"""``python -m dragon_mj.render``: see :mod:`dragon_mj.render.command`."""

import sys

from .command import main

if __name__ == "__main__":
    sys.exit(main())
