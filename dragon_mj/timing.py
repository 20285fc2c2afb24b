"""`python -m dragon_mj.timing`: the earlier name of :mod:`dragon_mj.bench` (the timing figures)."""

import sys

from .bench import main

if __name__ == "__main__":
    sys.exit(main())
