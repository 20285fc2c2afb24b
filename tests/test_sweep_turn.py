"""The sweep speaks for the turn (issue 24, point 5): question 4's proof in each row, equal to the API's, and an
infeasible turn a row whose status is its reason."""

from __future__ import annotations

from dragon_mj import api
from dragon_mj.outputs.sweep.task import answer_configuration
from dragon_mj.scenario import Scenario


def test_question_4_in_a_sweep_row_is_the_apis():
    """The row against the API on the same dragon, built in memory as the sweep builds it (the XML file's rounded
    body positions move the last bits)."""
    dragon = api.from_design()
    part = answer_configuration({}, {"margin_m": 0.1}, [4, 5])
    q4, q5 = part["answers"][4], part["answers"][5]
    assert q4["status"] == "ok" and q5["status"] == "ok"
    reference = api.question4(api.forget_turn_checks(dragon), Scenario(margin_m=0.1)).summary
    for key in ("feasible", "min_clearance_m", "min_clearance_time_s", "min_clearance_benches", "margin_m"):
        assert q4["summary"][key] == reference[key], key
    assert q5["summary"]["max_head_speed_mps"] == api.question5(dragon, Scenario(margin_m=0.1)).summary[
        "max_head_speed_mps"]


def test_an_infeasible_turn_is_a_row_with_its_reason():
    part = answer_configuration({}, {"margin_m": 0.3}, [4, 5])
    for q in (4, 5):
        assert part["answers"][q]["summary"] == {}
        assert "infeasible" in part["answers"][q]["status"] and "margin" in part["answers"][q]["status"]
