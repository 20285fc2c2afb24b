"""The work of one configuration, as run on a Dask worker: build the dragon, answer the questions.

:func:`answer_configuration` takes and returns plain data (dicts of numbers
and strings), so it ships to any worker that has dragon_mj installed; it
writes no file. The dragon is built in memory (MjSpec, no XML) and answered
through :mod:`dragon_mj.api`, the functions behind ``python -m dragon_mj.run``.
"""

from __future__ import annotations

import threading
import time

from dragon_mj import api
from dragon_mj.errors import DragonError
from dragon_mj.model.generate import DragonDesign
from dragon_mj.scenario import Scenario

# Questions a sweep answers: those with one number per configuration.
SWEEP_QUESTIONS = (2, 3, 5)

# The last dragon built by each worker thread (a DragonSim holds mutable MuJoCo data: one per thread).
_last = threading.local()


def _dragon(design: DragonDesign):
    """The dragon of ``design``, reused when this thread's previous configuration had the same design."""
    cached = getattr(_last, "dragon", None)
    if cached is not None and cached[0] == design:
        return cached[1]
    _last.dragon = None
    dragon = api.from_design(design)
    _last.dragon = (design, dragon)
    return dragon


def one_line(err: BaseException) -> str:
    """An error's message on one line."""
    text = " ".join(line.strip() for line in str(err).splitlines() if line.strip())
    return text or type(err).__name__


def answer_configuration(design: dict, scenario: dict, questions: list[int]) -> dict:
    """Answer ``questions`` for one configuration.

    Args:
      design: DragonDesign fields.
      scenario: Scenario fields (those not given keep their defaults).
      questions: question numbers, from :data:`SWEEP_QUESTIONS`.

    Returns:
      ``{"build_seconds": s, "answers": {q: {"status": "ok" or the reason, "summary": {...}, "seconds": s}}}``;
      a user-fixable error (a DragonError, or DragonDesign's ValueError for bad
      geometry) is that question's status; any other error is raised (a bug).
    """
    start = time.perf_counter()
    answers = {}
    try:
        dragon = _dragon(DragonDesign(**design))
    except (DragonError, ValueError) as err:
        reason = one_line(err)
        return {"build_seconds": time.perf_counter() - start,
                "answers": {q: {"status": reason, "summary": {}, "seconds": 0.0} for q in questions}}
    build_seconds = time.perf_counter() - start
    scene = Scenario(**scenario)
    for q in questions:
        begin = time.perf_counter()
        try:
            answers[q] = {"status": "ok", "summary": api.QUESTIONS[q](dragon, scene).summary}
        except DragonError as err:
            answers[q] = {"status": one_line(err), "summary": {}}
        answers[q]["seconds"] = time.perf_counter() - begin
    return {"build_seconds": build_seconds, "answers": answers}
