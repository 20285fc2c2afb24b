"""Shared command-line plumbing: one-line errors (exit 2), the scenario flags, signals as exceptions.

The scenario flags are generated from the metadata of :class:`~dragon_mj.scenario.Scenario`'s
fields (flag, unit, range, help); a command offers the subset it uses.
"""

from __future__ import annotations

import argparse
import contextlib
import re
import signal
import sys
from typing import Iterable, Iterator

from dragon_mj.cli import startup
from dragon_mj.scenario import Scenario, flag_fields
from dragon_mj.cli.startup import SIGNAL_WORDS

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM

_DECIMAL = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser that reports a usage error as one line (``error: ...``) and exits with 2."""

    def error(self, message: str):  # noqa: D102 (argparse's signature)
        print(f"error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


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


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived: raised in the main thread as KeyboardInterrupt is for SIGINT, and one (whatever cleans up
    after a Ctrl-C cleans up after it), with its own exit status."""


def signal_behind(err: BaseException) -> BaseException | None:
    """The KeyboardInterrupt or :class:`Terminated` that ``err`` was raised from or while handling, if any.

    Python wraps an exception raised inside some of its own machinery (a class's ``__set_name__`` while a
    module is imported, say) in a RuntimeError: a Ctrl-C that lands there surfaces as that error.
    """
    seen = set()
    while err is not None and id(err) not in seen:
        if isinstance(err, KeyboardInterrupt):          # Terminated is one too
            return err
        seen.add(id(err))
        err = err.__cause__ or err.__context__
    return None


def _raise_terminated(signum, frame):
    raise Terminated()


def signal_words(err: BaseException) -> str:
    """What the one line calls a Ctrl-C or SIGTERM (``err``, a KeyboardInterrupt or :class:`Terminated`)."""
    return SIGNAL_WORDS[signal.SIGTERM if isinstance(err, Terminated) else signal.SIGINT]


def signal_status(err: BaseException) -> int:
    """The exit status of a Ctrl-C (130) or SIGTERM (:class:`Terminated`, 143)."""
    return EXIT_TERMINATED if isinstance(err, Terminated) else EXIT_INTERRUPTED


def signal_exit(err: BaseException, outcome: str, separator: str = "; ") -> int:
    """Print the one line of a Ctrl-C or SIGTERM (``err``), ``error: interrupted; <outcome>``, and return its exit
    status; ``outcome`` says what the command leaves, e.g. ``"nothing written"``."""
    # On a terminal the line starts after the echoed ^C.
    print(("\n" if sys.stderr.isatty() else "") + f"error: {signal_words(err)}{separator}{outcome}", file=sys.stderr)
    return signal_status(err)


@contextlib.contextmanager
def sigterm_as_exception() -> Iterator[None]:
    """While inside, SIGTERM raises :class:`Terminated` (so ``finally`` blocks and cleanups run); an error
    raised from or while handling a Ctrl-C or SIGTERM (:func:`signal_behind`) leaves as that signal, so a
    command's handler of KeyboardInterrupt sees every signal."""
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    except Exception as err:
        signalled = signal_behind(err)
        if signalled is None:
            raise
        raise signalled from None
    finally:
        startup.hold_late_signals()     # a command's process: held until startup.finish discards them
        signal.signal(signal.SIGTERM, previous)
