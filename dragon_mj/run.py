"""The batch command: ``python -m dragon_mj.run`` answers the questions and writes the results.

Every answer is computed before anything is written; each file is then
written through a temporary file and a rename, so a failed run leaves no
partial file behind. Errors are one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import pandas as pd

from . import api
from .chain import ChainError
from .geometry import ModelError
from .files import write_text_atomic
from .model import default_model_path
from .scenario import Scenario, ScenarioError
from .xlsx import write_workbook

EXIT_BAD_INPUT = 2


class UsageError(ValueError):
    """Bad command-line input."""


def _parser() -> argparse.ArgumentParser:
    d = Scenario()
    p = argparse.ArgumentParser(
        prog="python -m dragon_mj.run",
        description="Answer the bench dragon questions (CUMCM 2024 A) on a MuJoCo dragon model and "
                    "write result workbooks and summary.json.")
    p.add_argument("--model", type=Path, default=None,
                   help=f"dragon MJCF model (default: {default_model_path()})")
    p.add_argument("--out", type=Path, default=Path("results"), help="output folder (default: %(default)s)")
    p.add_argument("--questions", default=None,
                   help="comma-separated question numbers (default: all: "
                        f"{','.join(str(q) for q in sorted(api.QUESTIONS))})")
    p.add_argument("--pitch", type=float, default=d.pitch_m, help="coil-in spiral pitch, m (%(default)s)")
    p.add_argument("--head-speed", type=float, default=d.head_speed_mps,
                   help="head's front handle speed, m/s (%(default)s)")
    p.add_argument("--start-turn", type=float, default=d.start_turn,
                   help="the head starts on this turn of the spiral, on the +x axis (%(default)s)")
    return p


def parse_questions(text: str | None) -> list[int]:
    """Question numbers from ``"1,2,4"``; all known ones when None."""
    if text is None:
        return sorted(api.QUESTIONS)
    out = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        if not part.isdigit() or int(part) not in api.QUESTIONS:
            known = ", ".join(str(q) for q in sorted(api.QUESTIONS))
            raise UsageError(f"unknown question '{part}' in --questions (known: {known})")
        if int(part) not in out:
            out.append(int(part))
    if not out:
        raise UsageError("--questions is empty")
    return sorted(out)


def scenario_from_args(args: argparse.Namespace) -> Scenario:
    """The Scenario the flags describe, validated."""
    scenario = Scenario(pitch_m=args.pitch, head_speed_mps=args.head_speed, start_turn=args.start_turn)
    scenario.validate()
    return scenario


def print_report(answer: api.Answer) -> None:
    """Print an answer's report tables and lines to stdout."""
    with pd.option_context("display.width", 200, "display.max_columns", 20, "display.float_format",
                           "{:.6f}".format):
        for title, body in answer.report:
            print(f"\n{title}")
            print(body.to_string() if isinstance(body, pd.DataFrame) else body)


def write_results(out: Path, model_path: Path, benches: int, answers: list[api.Answer]) -> list[Path]:
    """Write every answer's workbook and summary.json into ``out``; return the paths."""
    written = []
    for answer in answers:
        if answer.workbook:
            written.append(write_workbook(out / answer.workbook, answer.tables))
    summary_path = out / "summary.json"
    summary = {"model": str(model_path), "benches": benches}
    if summary_path.is_file():
        try:
            previous = json.loads(summary_path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            previous = {}
        # Keep answers of questions not asked this time only when they belong to the same model.
        if previous.get("model") == str(model_path) and previous.get("benches") == benches:
            summary.update({k: v for k, v in previous.items() if k.startswith("q")})
    summary.update({f"q{a.question}": a.summary for a in answers})
    summary = {k: summary[k] for k in ["model", "benches"] + sorted(k for k in summary if k.startswith("q"))}
    write_text_atomic(summary_path, json.dumps(summary, indent=2, ensure_ascii=False) + "\n")
    written.append(summary_path)
    return written


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        questions = parse_questions(args.questions)
        scenario = scenario_from_args(args)
        if args.out.exists() and not args.out.is_dir():
            raise UsageError(f"--out {args.out} is a file; give a folder")
        model_path = (args.model or default_model_path()).resolve()
        dragon = api.load(model_path)
        answers = []
        for q in questions:
            start = time.perf_counter()
            print(f"question {q} ...", end="", file=sys.stderr, flush=True)
            answers.append(api.QUESTIONS[q](dragon, scenario))
            print(f" done in {time.perf_counter() - start:.3f} s", file=sys.stderr)
        written = write_results(args.out, model_path, dragon.geometry.benches, answers)
    except (UsageError, ScenarioError, ModelError, ChainError, OSError) as err:
        print(f"\nerror: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"model: {model_path} ({dragon.geometry.benches} benches)")
    for answer in answers:
        print_report(answer)
    print("\nwrote " + ", ".join(str(p) for p in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
