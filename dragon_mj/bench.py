"""Timing figures: ``python -m dragon_mj.bench [--json]``.

Times each implemented question's computation on the default model (best of
several runs; loading the model and writing files excluded) and prints the
figures in seconds. With ``--json`` the last line is one JSON object
``{"q1": seconds, ...}``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from . import api
from .scenario import Scenario


def best_of(fn, repeats: int) -> float:
    """Smallest wall time (s) of ``repeats`` calls of ``fn``."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m dragon_mj.bench", description=__doc__.splitlines()[0])
    p.add_argument("--model", type=Path, default=None, help="dragon MJCF model (default: the bench dragon)")
    p.add_argument("--repeats", type=int, default=5, help="runs per question, best taken (%(default)s)")
    p.add_argument("--json", action="store_true", help="end with one line of JSON")
    args = p.parse_args(argv)
    if args.repeats < 1:
        print("error: --repeats must be at least 1", file=sys.stderr)
        return 2
    dragon = api.load(args.model)
    scenario = Scenario()
    figures = {}
    for q, fn in sorted(api.QUESTIONS.items()):
        figures[f"q{q}"] = best_of(lambda: fn(dragon, scenario), args.repeats)
        print(f"question {q}: {figures[f'q{q}'] * 1e3:10.3f} ms (best of {args.repeats})")
    if args.json:
        print(json.dumps(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
