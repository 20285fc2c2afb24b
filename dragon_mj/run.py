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
from .cli import EXIT_BAD_INPUT, OneLineParser
from .errors import DragonError
from .files import write_text_atomic
from .model import default_model_path
from .scenario import Scenario
from .xlsx import write_workbook


class UsageError(DragonError, ValueError):
    """Bad command-line input."""


def _parser() -> argparse.ArgumentParser:
    d = Scenario()
    p = OneLineParser(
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
    p.add_argument("--turn-pitch", type=float, default=d.turn_pitch_m,
                   help="spiral pitch of the turn-around questions 4 and 5, m (%(default)s)")
    p.add_argument("--turn-diameter", type=float, default=d.turn_diameter_m,
                   help="diameter of the turn-around disc, m (%(default)s)")
    p.add_argument("--radius-ratio", type=float, default=d.radius_ratio,
                   help="first turn-around arc's radius over the second's (%(default)s)")
    p.add_argument("--speed-limit", type=float, default=d.speed_limit_mps,
                   help="largest allowed handle speed in question 5, m/s (%(default)s)")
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
    scenario = Scenario(pitch_m=args.pitch, head_speed_mps=args.head_speed, start_turn=args.start_turn,
                        turn_pitch_m=args.turn_pitch, turn_diameter_m=args.turn_diameter,
                        radius_ratio=args.radius_ratio, speed_limit_mps=args.speed_limit)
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
    """Write every answer's workbook and summary.json (this run's answers only) into ``out``."""
    written = [write_workbook(out / a.workbook, a.tables) for a in answers if a.workbook]
    summary = {"model": str(model_path), "benches": benches}
    summary.update({f"q{a.question}": a.summary for a in answers})
    written.append(write_text_atomic(out / "summary.json", json.dumps(summary, indent=2, ensure_ascii=False) + "\n"))
    return written


def answer_all(dragon, scenario: Scenario, questions: list[int]) -> list[api.Answer]:
    """Compute the answers in order, showing progress on stderr."""
    answers = []
    for q in questions:
        start = time.perf_counter()
        print(f"question {q} ...", end="", file=sys.stderr, flush=True)
        try:
            answers.append(api.QUESTIONS[q](dragon, scenario))
        except BaseException:
            print(" failed", file=sys.stderr)
            raise
        print(f" done in {time.perf_counter() - start:.3f} s", file=sys.stderr)
    return answers


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        questions = parse_questions(args.questions)
        scenario = scenario_from_args(args)
        if args.out.exists() and not args.out.is_dir():
            raise UsageError(f"--out {args.out} is a file; give a folder")
        model_path = (args.model or default_model_path()).resolve()
        dragon = api.load(model_path)
        answers = answer_all(dragon, scenario, questions)
        written = write_results(args.out, model_path, dragon.geometry.benches, answers)
    except (DragonError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"model: {model_path} ({dragon.geometry.benches} benches)")
    for answer in answers:
        print_report(answer)
    print("\nwrote " + ", ".join(str(p) for p in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
