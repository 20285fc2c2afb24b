"""One computation in a forked child process, beside the caller's own work: the batch command answers
question 3 (its pitch search, the longest question) on a second core while it answers the others, then
shares the figures with another and has a third write the workbooks.

The child is a ``fork`` of the caller, so it has the dragon already loaded and needs no import. It sends
its result back pickled through a pipe and ends with ``os._exit`` (no cleanup of the caller's runs in it):

* a result: returned by :meth:`Forked.result`;
* a :class:`~dragon_mj.errors.DragonError` (an input with no answer): raised again in the caller as a
  DragonError with the same message; an OSError (a file that cannot be written) as an OSError with the same
  errno, words and file;
* anything else (a bug): raised in the caller as :class:`ForkedError` holding the child's traceback.

Ctrl-C and SIGTERM: the child takes the default action (it ends at once, silently; a Ctrl-C reaches the
whole process group), and the caller, whose own handling prints the one line, calls :meth:`Forked.cancel`
on its way out, which kills and reaps the child. A caller killed outright takes the child with it (Linux's
parent-death signal). Nothing is left running, and no zombie. The child holds none of the caller's standard
streams (they are /dev/null in it); it holds the caller's other open files until it ends (the run starts
question 3's child before it locks the output folder).
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import sys
import traceback
from typing import Any, Callable

from dragon_mj.errors import DragonError


class ForkedError(RuntimeError):
    """The child failed on an error that is not a DragonError, or ended without a result."""


def available() -> bool:
    """Whether a second process can run beside this one: ``fork`` exists (Linux) and there are two cores."""
    return hasattr(os, "fork") and sys.platform.startswith("linux") and (os.cpu_count() or 1) >= 2


class Forked:
    """``fn(*args)`` started in a forked child process."""

    def __init__(self, fn: Callable[..., Any], *args: Any):
        read, write = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        parent = os.getpid()
        pid = os.fork()
        if pid == 0:
            _child(parent, read, write, fn, args)       # does not return
        os.close(write)
        self._pid: int | None = pid
        self._read: int | None = read

    def ready(self) -> bool:
        """Whether :meth:`result` would not wait: the child has sent its result, or ended."""
        return self._read is None or bool(select.select([self._read], [], [], 0)[0])

    def result(self) -> Any:
        """Wait for the child; return its result, or raise its error (see the module's docstring)."""
        chunks = []
        while chunk := os.read(self._read, 1 << 16):
            chunks.append(chunk)
        self._reap()
        if not chunks:
            raise ForkedError("the second process ended without a result")
        kind, value = pickle.loads(b"".join(chunks))
        if kind == "ok":
            return value
        if kind == "dragon":
            raise DragonError(value)
        if kind == "oserror":
            raise OSError(*value) if value[0] is not None else OSError(value[1])
        raise ForkedError(f"in the second process:\n{value}")

    def cancel(self) -> None:
        """Kill the child if it still runs, and reap it (nothing happens once :meth:`result` returned)."""
        if self._pid is not None:
            try:
                os.kill(self._pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self._reap()

    def _reap(self) -> None:
        if self._read is not None:
            os.close(self._read)
            self._read = None
        if self._pid is not None:
            os.waitpid(self._pid, 0)
            self._pid = None


def _child(parent: int, read: int, write: int, fn: Callable[..., Any], args: tuple) -> None:
    """The child's whole life: compute, send, ``os._exit`` (0 once sent, 1 if even that failed).

    It ends with its parent, however the parent ends (Linux's parent-death signal, SIGKILL), and keeps
    none of the parent's standard streams (a caller waiting for their end is not kept waiting by it)."""
    status = 1
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        _die_with_parent()
        if os.getppid() != parent:          # the parent ended before that took effect
            return
        os.close(read)
        null = os.open(os.devnull, os.O_RDWR)
        for fd in (0, 1, 2):
            os.dup2(null, fd)
        os.close(null)
        try:
            payload = pickle.dumps(("ok", fn(*args)))
        except DragonError as err:
            payload = pickle.dumps(("dragon", str(err)))
        except OSError as err:
            payload = pickle.dumps(("oserror", (err.errno, err.strerror, err.filename)))
        except BaseException:  # noqa: BLE001 (a bug: its traceback goes to the caller)
            payload = pickle.dumps(("bug", traceback.format_exc()))
        view = memoryview(payload)
        while view:
            view = view[os.write(write, view):]
        status = 0
    finally:
        os._exit(status)


def _die_with_parent() -> None:
    """Ask Linux to send this process SIGKILL when its parent ends (``prctl(PR_SET_PDEATHSIG)``)."""
    import ctypes

    pr_set_pdeathsig = 1
    ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)

