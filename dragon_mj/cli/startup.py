"""A Ctrl-C or SIGTERM while a command is still importing: one line, and the signal's exit status.

Every command's ``__main__`` (run, model, bench and its old name timing, render, view, sweep, and the
render and sweep timing scripts) imports this first and calls :func:`prepare` (or :func:`install`, where
MuJoCo needs its window library) before numpy, pandas and MuJoCo are imported (about 0.3 s), and
:func:`finish` at the end (:func:`ignore_signals`; a signal after its own handling ends is held by
:func:`hold_late_signals` until then: a late signal does not turn its status into a kill). Until the command
sets its own handling (:func:`release`, then :func:`dragon_mj.cli.common.sigterm_as_exception`),
a signal prints ``error: interrupted; no result written`` (or ``terminated
(SIGTERM)``) and ends the process at once, with 130 or 143. Nothing has been
written by then. (Without it, SIGINT there printed a KeyboardInterrupt
traceback and SIGTERM killed the process by the signal.)

:func:`import_mujoco_without_gl` then imports MuJoCo without its OpenGL
window library: glfw's import runs a version check in a child process (0.05
s), which a signal at that moment left writing a BrokenPipeError traceback to
the command's stderr. The batch command renders in subprocesses of its own; the
model and bench commands do not render.
"""

from __future__ import annotations

import os
import signal
import sys

# What each signal's one line calls it (dragon_mj.cli.common's lines too).
SIGNAL_WORDS = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated (SIGTERM)"}
_OUTCOME = ["nothing written"]
_COMMAND = [False]          # whether install() made this process a command's


def _exit_now(signum, frame) -> None:
    try:
        # On a terminal the line starts after the echoed ^C.
        sys.stderr.write(("\n" if sys.stderr.isatty() else "") + f"error: {SIGNAL_WORDS[signum]}; {_OUTCOME[0]}\n")
        sys.stderr.flush()
    finally:
        os._exit(128 + signum)


def install(outcome: str = "nothing written") -> None:
    """Until :func:`release`, SIGINT and SIGTERM end the process in one line, ``error: interrupted;
    <outcome>`` (nothing has been written then). Marks this process a command's (:func:`hold_late_signals`)."""
    _OUTCOME[0] = outcome
    _COMMAND[0] = True
    for signum in SIGNAL_WORDS:
        signal.signal(signum, _exit_now)


def hold_late_signals() -> None:
    """In a command's process (:func:`install`): from here on SIGINT and SIGTERM are blocked, and
    :func:`finish` discards them. For the end of the command's own handling (its
    :func:`dragon_mj.cli.common.sigterm_as_exception` block), which gives SIGTERM its default action back: a signal
    between there and :func:`finish` would otherwise kill the process, its status lost. Nothing elsewhere."""
    if _COMMAND[0]:
        signal.pthread_sigmask(signal.SIG_BLOCK, set(SIGNAL_WORDS))


def prepare(outcome: str = "nothing written") -> None:
    """A command's first step as ``__main__``: :func:`install`, then :func:`import_mujoco_without_gl`."""
    install(outcome)
    import_mujoco_without_gl()


def release() -> None:
    """Python's own SIGINT handling (KeyboardInterrupt) and the default SIGTERM back, where :func:`install`
    set them (a command called from Python keeps its caller's handlers)."""
    for signum, default in ((signal.SIGINT, signal.default_int_handler), (signal.SIGTERM, signal.SIG_DFL)):
        if signal.getsignal(signum) is _exit_now:
            signal.signal(signum, default)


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


def ignore_signals() -> None:
    """From here on SIGINT and SIGTERM are ignored (and discarded, if :func:`hold_late_signals` held one): for
    a command that has ended (its lines printed, its status known) and only exits, so that a late signal does
    not turn its status into a kill."""
    for signum in SIGNAL_WORDS:
        signal.signal(signum, signal.SIG_IGN)


def finish(status: int) -> None:
    """A command's last step as ``__main__``: :func:`ignore_signals` (its teardown takes a moment), then exit
    with ``status``."""
    ignore_signals()
    sys.exit(status)
