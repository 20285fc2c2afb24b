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
from .cli import EXIT_BAD_INPUT, OneLineParser, add_scenario_flags, scenario_from_args
from .errors import DragonError
from .files import write_text_atomic
from .model import default_model_path
from .scenario import Scenario
from .xlsx import write_workbook


class UsageError(DragonError, ValueError):
    """Bad command-line input."""


def _parser() -> argparse.ArgumentParser:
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
    p.add_argument("--render", action="store_true",
                   help="also render the default clips (coil-in to termination, turn-around) as MP4s in render/")
    p.add_argument("--no-figures", action="store_true",
                   help="do not write the figures (figures/*.png, *.svg) and report.html")
    p.add_argument("--lang", choices=("en", "zh"), default="en",
                   help="language of the figures' labels (zh needs Noto Sans CJK; default: %(default)s)")
    add_scenario_flags(p)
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
        if not args.no_figures:
            from .figures import check_language  # (imports matplotlib: only when figures are wanted)

            check_language(args.lang)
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
    videos: list[Path] = []
    status = render_default_clips(model_path, scenario, videos) if args.render else 0
    if not args.no_figures:
        from .report import write_figures_and_report

        try:
            pages = write_figures_and_report(args.out, answers, dragon, scenario, args.lang, videos, model_path)
        except (DragonError, OSError) as err:
            print(f"error: {err}", file=sys.stderr)
            return EXIT_BAD_INPUT
        print(f"wrote {len(pages) - 1} figure files and {pages[-1]}")
    return status


def render_default_clips(model_path: Path, scenario: Scenario, clips: list[Path] | None = None) -> int:
    """Render the default clips (``--render``), appending their paths to ``clips``; the exit status of the run."""
    from . import render

    try:
        made = render.default_clips(model_path, None, scenario)
    except render.GLUnavailable as err:
        print(f"error: {err}", file=sys.stderr)
        return render.EXIT_CANNOT_RENDER
    except (DragonError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if clips is not None:
        clips.extend(made)
    print("rendered " + ", ".join(str(p) for p in made))
    return 0


if __name__ == "__main__":
    sys.exit(main())
