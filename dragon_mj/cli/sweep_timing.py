"""Sweep throughput: ``python -m dragon_mj.benchmark --sweep [--json]``.

Runs one grid of 16 configurations of question 2 (the full dragon, width by
body length, so every configuration builds its own model) on a LocalCluster
of one worker and of two, each into a fresh folder, alternating for a few
rounds and keeping each one's fastest run. It reports the speed-up and the
per-configuration overhead: the workers' wall time not spent answering, as
a fraction of the time spent answering, split into building the dragons and
the rest (scheduling, transfer, writing, idle workers). Cluster start-up is
reported apart. On cores shared with other work the wall-clock speed-up
says little; the ratio of workers kept busy on average, two against one, is
the speed-up on cores of its own. Goals (issue 12): speed-up at least 1.7
with two workers, overhead under 20%.
``--grid scenario`` sweeps pitch by head speed instead, one dragon per worker.
"""

from __future__ import annotations



import argparse
import json
import tempfile
import time

from dragon_mj.cli.common import help_line, signal_exit, signals_unwrapped
from dragon_mj.outputs.sweep.engine import run_sweep

GRID = {"--width": "0.26:0.35:0.03", "--body-length": "2.0:2.6:0.2"}
# The same size of grid over scenario axes only: a worker builds the dragon once and reuses it.
SCENARIO_GRID = {"--pitch": "0.45:0.6:0.05", "--head-speed": "0.5:2:0.5"}


def measure(workers: int, axes=GRID, questions=(2,)) -> dict:
    """One sweep on a fresh LocalCluster of ``workers``: wall, answering and building seconds."""
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        result = run_sweep(axes, questions, out=out, workers=workers, figures=False)
        total = time.perf_counter() - start
    answering = result.compute_s - result.build_s
    return {"workers": workers, "configurations": len(result.table), "wall_s": result.wall_s,
            "with_cluster_start_s": total, "answering_s": answering, "building_s": result.build_s,
            "overhead_fraction": (result.wall_s * workers - answering) / answering,
            "building_fraction": result.build_s / answering,
            "engine_fraction": (result.wall_s * workers - result.compute_s) / answering,
            "busy_workers": result.compute_s / result.wall_s}


def main(argv: list[str] | None = None) -> int:
    try:
        with signals_unwrapped():
            return _timing(argv)
    except KeyboardInterrupt as err:          # Ctrl-C, or SIGTERM (cli.Terminated): the sweeps were temporary
        return signal_exit(err, "nothing written")


def _timing(argv: list[str] | None) -> int:
    """The command's work (see the module); its exit status."""
    p = argparse.ArgumentParser(prog="python -m dragon_mj.benchmark --sweep", description=help_line(__doc__))
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.add_argument("--grid", choices=("model", "scenario"), default="model",
                   help="model: width by body length (a dragon built per configuration); scenario: pitch by "
                        "head speed (one dragon per worker) (default: %(default)s)")
    p.add_argument("--rounds", type=int, default=3,
                   help="alternate one and two workers this many times and keep each one's fastest run, the "
                        "least disturbed by other work on the machine (default: %(default)s)")
    args = p.parse_args(argv)
    axes = GRID if args.grid == "model" else SCENARIO_GRID
    runs = {1: [], 2: []}
    for _ in range(max(1, args.rounds)):
        for workers in (1, 2):
            runs[workers].append(measure(workers, axes))
    one, two = (min(runs[w], key=lambda m: m["wall_s"]) for w in (1, 2))
    report = {"grid": axes, "rounds": len(runs[1]), "one_worker": one, "two_workers": two,
              "walls_s": {str(w): [m["wall_s"] for m in runs[w]] for w in runs},
              "speedup": one["wall_s"] / two["wall_s"],
              # Workers kept busy with two over with one: the speed-up on cores not shared with other work.
              "busy_ratio": two["busy_workers"] / one["busy_workers"],
              # How much slower each configuration ran with two workers (other load on the cores shows here).
              "answering_slowdown": two["answering_s"] / one["answering_s"]}
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print("grid: " + " ".join(f"{k} {v}" for k, v in axes.items()) + f"; fastest of {len(runs[1])} rounds")
    for w in runs:
        print(f"  {w} worker(s), every round: " + ", ".join(f"{m['wall_s']:.2f} s" for m in runs[w]))
    for m in (one, two):
        print(f"{m['workers']} worker(s): {m['configurations']} configurations in {m['wall_s']:.2f} s "
              f"({m['with_cluster_start_s']:.2f} s with the cluster's start); answering {m['answering_s']:.2f} s, "
              f"building {m['building_s']:.2f} s; overhead {100 * m['overhead_fraction']:.0f}% of answering: "
              f"building {100 * m['building_fraction']:.0f}%, scheduling, transfer, writing and idle workers "
              f"{100 * m['engine_fraction']:.0f}%; {m['busy_workers']:.2f} workers busy on average")
    print(f"speed-up with two workers: {report['speedup']:.2f}x; each configuration's answer took "
          f"{report['answering_slowdown']:.2f}x as long as with one (cores shared with other work show here); "
          f"busy workers {report['busy_ratio']:.2f}x (the speed-up on cores of its own)")
    return 0

