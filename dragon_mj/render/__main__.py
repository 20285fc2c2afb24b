"""``python -m dragon_mj.render``: see :mod:`dragon_mj.render.command`."""

import sys

from .. import startup
from .command import main

if __name__ == "__main__":
    exit_status = main()
    startup.ignore_signals()      # the command has ended: it exits with its status (teardown takes a moment)
    sys.exit(exit_status)
