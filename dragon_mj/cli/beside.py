"""The batch command's second process: a fork of it, as a :mod:`multiprocessing` pool of one worker.

One answers question 3 beside the others; then a new one (a fork that has the answers) takes the figures,
the page and the workbooks one at a time from the back of their list while the command works from the
front (:func:`share`; docs/cli.md).
The worker ignores SIGINT (the command handles a Ctrl-C and terminates the pool), takes SIGTERM's default
action (``Pool.terminate`` sends it) and holds none of the command's standard streams.
"""

from __future__ import annotations

import collections
import multiprocessing
import multiprocessing.pool
import os
import signal
import traceback
from typing import Any, Callable

from dragon_mj.errors import DragonError

# Items the worker holds at a time (while it makes one, the next waits in its queue: it does not idle until this
# process next looks; at the end this process waits for at most one item more than it would with one).
AHEAD = 2
# How often a wait for the worker looks whether it still lives (s).
WATCH_S = 0.1
# The worker's state, from the fork (set by _start_worker; not pickled).
_STATE: list = []


def two_cores() -> bool:
    """Whether a second process can run beside this one: ``fork`` exists and there are two cores."""
    return "fork" in multiprocessing.get_all_start_methods() and (os.cpu_count() or 1) >= 2


class Worker:
    """A second process holding ``state`` (a fork has it: nothing is pickled); :meth:`terminate` ends it (so
    does the end of a ``with`` block)."""

    def __init__(self, *state: Any):
        before = set(multiprocessing.active_children())
        self._pool = multiprocessing.get_context("fork").Pool(1, initializer=_start_worker, initargs=state)
        self._processes = set(multiprocessing.active_children()) - before

    def submit(self, fn: Callable, *args: Any) -> Job:
        """``fn(*state, *args)`` in the worker (``fn`` a module's function)."""
        return Job(self._pool.apply_async(_in_worker, (fn, args)), self._processes)

    def terminate(self) -> None:
        self._pool.terminate()

    def __enter__(self) -> Worker:
        return self

    def __exit__(self, *exc) -> None:
        self.terminate()


class Job:
    """A call in the worker: :meth:`ready`, and :meth:`get`, its result or its error (a DragonError or an
    OSError as one with the same message, a bug as a RuntimeError holding its traceback)."""

    def __init__(self, result: multiprocessing.pool.AsyncResult, processes: set):
        self._result, self._processes = result, processes

    def ready(self) -> bool:
        return self._result.ready()

    def get(self) -> Any:
        """The result; ChildProcessError when the worker ended without it (killed alone, say)."""
        while not self._result.ready():
            self._result.wait(WATCH_S)
            if not self._result.ready() and not all(p.is_alive() for p in self._processes):
                raise ChildProcessError("the second process ended without its result; run again, or with "
                                        "--one-process")
        return self._result.get()


def share(items: list, make: Callable, *state: Any, parallel: bool = True) -> None:
    """``make(*state, item)`` for every item: here from the front of ``items``; with ``parallel``, a second
    process (a fork holding ``state``) takes the next item from the back as it finishes one (it holds
    :data:`AHEAD`); no estimate of the items' times."""
    if not parallel or len(items) < 2:
        for item in items:
            make(*state, item)
        return
    todo = collections.deque(items)
    with Worker(*state) as worker:             # (its end terminates the worker, however the block ends)
        jobs = collections.deque(worker.submit(make, todo.pop()) for _ in range(min(AHEAD, len(todo) - 1)))
        while todo:
            if jobs and jobs[0].ready():
                jobs.popleft().get()
                jobs.append(worker.submit(make, todo.pop()))
            else:
                make(*state, todo.popleft())
        for job in jobs:
            job.get()


def _start_worker(*state: Any) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    os.close(null)
    _STATE[:] = state


def _in_worker(fn: Callable, args: tuple) -> Any:
    """``fn(*state, *args)``, its error as one that travels whatever its class (see :class:`Job`)."""
    try:
        return fn(*_STATE, *args)
    except DragonError as err:
        raise DragonError(str(err)) from None
    except OSError as err:
        raise (OSError(err.errno, err.strerror, err.filename) if err.errno is not None else OSError(str(err))) from None
    except Exception:  # noqa: BLE001 (a bug: its traceback goes to the command)
        raise RuntimeError("in the second process:\n" + traceback.format_exc()) from None
