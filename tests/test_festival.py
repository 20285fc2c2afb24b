"""A festival-scale dragon (1,000 benches): the answers that the physics keeps near the head equal the
default dragon's, and the tables' first 224 handles are the same numbers."""

from __future__ import annotations

import numpy as np
import pytest

from dragon_mj import api
from dragon_mj.questions import tables
from dragon_mj.model.loading import model_from_text
from dragon_mj.model.generate import DragonDesign, model_text
from dragon_mj.scenario import Scenario
from dragon_mj.driver.sim import DragonSim

BENCHES = 1000


@pytest.fixture(scope="module")
def long_dragon():
    # Parsed in chunks, as load_model parses a long file (dragon_mj.model.chunked_xml).
    return DragonSim(model_from_text(model_text(DragonDesign(benches=BENCHES))))


def test_the_long_dragon_is_the_default_one_extended(long_dragon, dragon):
    assert long_dragon.geometry.benches == BENCHES
    n = dragon.geometry.benches
    np.testing.assert_array_equal(long_dragon.geometry.handle_distance_m[:n], dragon.geometry.handle_distance_m)


@pytest.mark.parametrize("question", [1, 4])
def test_motion_tables_agree_on_the_first_224_handles(long_dragon, answers, question):
    long = api.QUESTIONS[question](long_dragon, Scenario())
    for sheet, table in answers(question).tables.items():
        per_handle = 2 if sheet == tables.POSITION_SHEET else 1
        rows = per_handle * 224
        theirs = long.tables[sheet]
        assert theirs.shape == (per_handle * (BENCHES + 1), table.shape[1])
        np.testing.assert_array_equal(theirs.to_numpy()[:rows], table.to_numpy()[:rows])
        assert list(theirs.columns) == list(table.columns)
    if question == 4:
        assert long.summary["turn_length_m"] == answers(4).summary["turn_length_m"]


def test_termination_is_the_same_moment_and_pair(long_dragon, answers):
    long = api.question2(long_dragon)
    assert long.summary == answers(2).summary
    ours, theirs = answers(2).tables[tables.SNAPSHOT_SHEET], long.tables[tables.SNAPSHOT_SHEET]
    assert theirs.shape[0] == BENCHES + 1
    np.testing.assert_array_equal(theirs.to_numpy()[:224], ours.to_numpy()[:224])


def test_minimum_pitch_is_the_same(long_dragon, answers):
    long = api.question3(long_dragon)
    assert long.detail.pitch_m == answers(3).detail.pitch_m
    assert long.detail.benches == answers(3).detail.benches


def test_speed_limit_is_the_same(long_dragon, answers):
    long_answer = api.question5(long_dragon)
    long, ours = long_answer.summary, answers(5).summary
    for key in ("max_head_speed_mps", "peak_speed_ratio", "peak_handle", "peak_handle_label", "tied_handles",
                "where"):
        assert long[key] == ours[key], key
    # Proved, as the default dragon's, from the handles around the turn (dragon_mj.questions.speed), not by
    # solving all 1,001 handles over the 1,765 m window.
    assert long_answer.detail.method == answers(5).detail.method == "reduced"
    # Where the peak is, found by a bracketing search over a window that spans the whole dragon: to 1e-6 s.
    assert long["peak_time_s_at_1_mps"] == pytest.approx(ours["peak_time_s_at_1_mps"], abs=1e-6)


def test_the_speed_curve_of_a_long_dragon_keeps_to_its_budget(long_dragon):
    from dragon_mj.outputs.figures import data
    from dragon_mj.kinematics.turn_window import fastest_handles, scan_window_m, unit_speed_motion

    motion = unit_speed_motion(long_dragon.geometry, Scenario())
    lo, hi = scan_window_m(motion)
    step = max(data.RATIO_STEP_M, (hi - lo) / data.RATIO_MOMENTS)
    grid = np.arange(lo, hi + step, step)
    kept = data._thinned(motion, grid)
    counts = np.array([fastest_handles(motion, float(s)) for s in kept])
    # The window's ends, points of the grid, denser where few handles can be the fastest (near the head's
    # entry, where the peak is), and the budget's handle-moments in all (and the last two samples' handles;
    # every grid point would be 798,000 of them here).
    assert kept[0] == grid[0] and kept[-1] == grid[-1] and np.all(np.isin(kept, grid))
    assert np.all(kept[1:] - kept[:-1] >= step * (1 - 1e-9))
    assert counts.sum() <= data.RATIO_HANDLE_MOMENTS + 2 * counts.max() and kept.size < grid.size / 2
    early = kept < lo + 50.0
    assert np.array_equal(kept[early], grid[grid < lo + 50.0])
