"""Shared command-line plumbing: one-line errors (exit 2), the scenario flags, signals' one lines.

The scenario flags are generated from the metadata of :class:`~dragon_mj.scenario.Scenario`'s
fields (flag, unit, range, help); a command offers the subset it uses.
"""

from __future__ import annotations

import argparse
import contextlib
import re
import sys
from typing import Iterable, Iterator

from dragon_mj.cli.startup import (EXIT_INTERRUPTED, EXIT_TERMINATED, Terminated, signal_behind, signal_exit,
                                   signal_status, signal_words)
from dragon_mj.scenario import Scenario, flag_fields

__all__ = ["EXIT_BAD_INPUT", "EXIT_INTERRUPTED", "EXIT_TERMINATED", "OneLineParser", "SCENARIO_FLAGS", "Terminated",
           "add_scenario_flags", "decimal", "help_line", "scenario_argv", "scenario_from_args", "signal_behind", "signal_exit",
           "signal_status", "signal_words", "signals_unwrapped"]

EXIT_BAD_INPUT = 2

_DECIMAL = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser that reports a usage error as one line (``error: ...``) and exits with 2."""

    def error(self, message: str):  # noqa: D102 (argparse's signature)
        print(f"error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def help_line(doc: str) -> str:
    """A module docstring's first line as a ``--help`` description: its double backticks (reST literals) dropped."""
    return doc.strip().splitlines()[0].replace("``", "")


def decimal(text: str) -> float:
    """A flag's number: ASCII decimal notation only (``0.55``, ``1e-3``; not ``١``, ``nan``, ``1_0``)."""
    if not _DECIMAL.fullmatch(text):
        raise argparse.ArgumentTypeError(f"'{text}' is not a decimal number")
    return float(text)


# (flag, Scenario field, help text with its unit) of every scenario flag, from the Scenario's metadata.
SCENARIO_FLAGS = tuple(
    (f.metadata["flag"], f.name, f.metadata["help"] + (f", {f.metadata['unit']}" if f.metadata["unit"] else ""))
    for f in flag_fields())


def add_scenario_flags(parser: argparse.ArgumentParser, fields: Iterable[str] | None = None) -> None:
    """Add one flag per scenario parameter (only the Scenario ``fields`` named, if given), with its default,
    unit and range in the help."""
    defaults = Scenario()
    group = parser.add_argument_group("scenario (defaults: the problem's)")
    for field in flag_fields(None if fields is None else list(fields)):
        flag, unit = field.metadata["flag"], field.metadata["unit"]
        low, high = field.metadata["range"]
        group.add_argument(flag, dest=field.name, type=decimal, default=getattr(defaults, field.name),
                           metavar=flag[2:].upper().replace("-", "_"),
                           help=f"{field.metadata['help']} ({unit + ', ' if unit else ''}{low:g} .. {high:g}; "
                                "default %(default)s)")


def scenario_from_args(args: argparse.Namespace) -> Scenario:
    """The validated Scenario that the scenario flags in ``args`` describe (absent flags keep their defaults)."""
    values = {f.name: getattr(args, f.name) for f in flag_fields() if hasattr(args, f.name)}
    scenario = Scenario(**values)
    scenario.validate()
    return scenario


def scenario_argv(scenario: Scenario, fields: Iterable[str] | None = None) -> list[str]:
    """The scenario flags (only those of ``fields``, if given) that reproduce ``scenario`` on another command line."""
    argv = []
    for field in flag_fields(None if fields is None else list(fields)):
        argv += [field.metadata["flag"], repr(getattr(scenario, field.name))]
    return argv


@contextlib.contextmanager
def signals_unwrapped() -> Iterator[None]:
    """An error raised from or while handling a Ctrl-C or SIGTERM (:func:`signal_behind`) leaves as that
    signal, so a command's handler of KeyboardInterrupt sees every signal."""
    try:
        yield
    except Exception as err:
        signalled = signal_behind(err)
        if signalled is None:
            raise
        raise signalled from None
