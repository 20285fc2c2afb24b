"""A command's signals from its first line: SIGINT and SIGTERM raise exceptions its own handling catches.

Every command's ``__main__`` imports this (it imports no numpy) and calls :func:`run_command` with a loader
of its ``main``: the loader's imports (numpy, pandas, MuJoCo: about 0.3 s) run with the handlers set, so a
signal while the command still imports is one line, ``error: interrupted; <outcome>`` (or ``terminated
(SIGTERM)``), and 130 or 143. Then ``main`` runs; its own handling prints the line of a later signal.
:func:`import_mujoco_without_gl` imports MuJoCo without its window library (see docs/cli.md).
"""

from __future__ import annotations

import os
import signal
import sys
from typing import Callable, NoReturn

# What each signal's one line calls it.
SIGNAL_WORDS = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated (SIGTERM)"}
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived: raised in the main thread as KeyboardInterrupt is for SIGINT, and one (whatever cleans up
    after a Ctrl-C cleans up after it), with its own exit status."""


def _raise_terminated(signum, frame):
    raise Terminated()


def install() -> None:
    """From here on SIGINT raises KeyboardInterrupt and SIGTERM :class:`Terminated` (in the main thread)."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, _raise_terminated)


def signal_behind(err: BaseException | None) -> BaseException | None:
    """The KeyboardInterrupt or :class:`Terminated` that ``err`` is, or was raised from or while handling.

    Python wraps an exception raised inside some of its own machinery (a class's ``__set_name__`` while a
    module is imported, say) in a RuntimeError: a Ctrl-C that lands there surfaces as that error."""
    seen = set()
    while err is not None and id(err) not in seen:
        if isinstance(err, KeyboardInterrupt):          # Terminated is one too
            return err
        seen.add(id(err))
        err = err.__cause__ or err.__context__
    return None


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


def run_command(load_main: Callable[[], Callable[[], int]], outcome: str) -> NoReturn:
    """A command's whole life as ``__main__``: :func:`install`, ``load_main()`` (its imports; a signal there is
    the one line with ``outcome``), then exit with ``main()``'s status (a signal after main's own handling:
    the signal's status, no second line).

    Ignores signals once main has returned: in the teardown (atexit, threads) one would print a traceback."""
    install()
    try:
        main = load_main()
    except BaseException as err:
        signalled = signal_behind(err)
        if signalled is None:
            raise
        sys.exit(signal_exit(signalled, outcome))
    try:
        status = main()
    except KeyboardInterrupt as err:    # after main's own handling ended: its lines are out
        status = signal_status(err)
    for signum in SIGNAL_WORDS:
        signal.signal(signum, signal.SIG_IGN)
    sys.exit(status)


def import_mujoco_without_gl() -> None:
    """Import MuJoCo with ``MUJOCO_GL=disable`` for the import only (it reads the variable then; the
    environment is left as it was, for subprocesses), unless MuJoCo is imported or ``MUJOCO_GL`` set already."""
    if "mujoco" in sys.modules or "MUJOCO_GL" in os.environ:
        return
    os.environ["MUJOCO_GL"] = "disable"
    try:
        import mujoco  # noqa: F401
    finally:
        del os.environ["MUJOCO_GL"]
