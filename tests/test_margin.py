"""The margin (issue 24, point 1): two benches closer than ``--margin`` count as touching in questions 2 to 5.

Margin 0 gives the answers without it to the bit; with a margin each answer is checked against the exact
rectangles of :mod:`reference.rectangles`, independently of the scans.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from reference import rectangles as rect_reference
from dragon_mj import api
from dragon_mj.cli.common import add_scenario_flags, scenario_from_args
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.kinematics.turn_window import scan_window_m, unit_speed_motion
from dragon_mj.proofs.clearance import CoilScan
from dragon_mj.questions.pitch import find_min_pitch
from dragon_mj.questions.termination import find_termination
from dragon_mj.questions.turnaround import TurnInfeasibleError, check_turn
from dragon_mj.scenario import Scenario, ScenarioError

MARGIN_M = 0.1
# The default turn's smallest clearance (m): a margin below it keeps the turn, one above refuses it.
TURN_CLEARANCE_M = 0.279043


def _clearance(geometry, xy: np.ndarray) -> float:
    """The smallest exact distance (m) over non-neighbour benches with handles at ``xy`` (handles, 2)."""
    return rect_reference.min_clearance(geometry, xy)[0]


def _pair_distance(geometry, xy: np.ndarray, benches: tuple[int, int]) -> float:
    """The exact distance (m) of the 1-based pair ``benches`` with handles at ``xy``."""
    rects = rect_reference.corners(geometry, xy)
    return rect_reference.signed_distance(rects[benches[0] - 1], rects[benches[1] - 1])


def _capsule_gap(p0, p1, q0, q1, half_widths) -> np.ndarray:
    """A lower bound (m) of the distance of two boards with axes p0-p1 and q0-q1 (last axis the plane):
    their axes' distance (0 where they cross) less their half widths summed."""
    def to_segment(x, a, b):
        ab = b - a
        w = np.clip(np.sum((x - a) * ab, axis=-1) / np.sum(ab * ab, axis=-1), 0.0, 1.0)
        return np.linalg.norm(x - (a + w[..., None] * ab), axis=-1)

    def side(o, a, b):
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])

    apart = np.minimum(np.minimum(to_segment(p0, q0, q1), to_segment(p1, q0, q1)),
                       np.minimum(to_segment(q0, p0, p1), to_segment(q1, p0, p1)))
    cross = (side(p0, p1, q0) * side(p0, p1, q1) <= 0) & (side(q0, q1, p0) * side(q0, q1, p1) <= 0)
    return np.where(cross, 0.0, apart) - half_widths


def _closest_over(geometry, motion, times_s: np.ndarray, within_m: float, block: int = 64) -> float:
    """The smallest exact clearance (m) over ``times_s`` of ``motion``, where it is below ``within_m`` (else
    ``within_m``): every bench's rectangle as :func:`reference.rectangles.bench_corners` builds it, the pairs
    whose capsules come within ``within_m`` measured by :func:`reference.rectangles.signed_distances`."""
    g = geometry
    i, j = np.triu_indices(g.benches, k=2)
    best = within_m
    for first in range(0, times_s.size, block):
        xy = np.moveaxis(motion.states(times_s[first:first + block]).xy_m, 1, 0)       # (T, handles, 2)
        front, rear = xy[:, :-1], xy[:, 1:]
        u = (front - rear) / np.linalg.norm(front - rear, axis=-1, keepdims=True)
        n = np.stack((-u[..., 1], u[..., 0]), axis=-1)
        ahead = front + g.front_reach_m[:, None] * u
        behind = front - (g.handle_distance_m + g.rear_reach_m)[:, None] * u
        hw = g.half_width_m[:, None]
        rects = np.stack((behind - hw * n, ahead - hw * n, ahead + hw * n, behind + hw * n), axis=-2)
        # Enclosing circles first (cheap), then capsules, then the exact distance of the pairs left.
        centres = 0.5 * (ahead + behind)
        reach = np.linalg.norm(rects[..., 0, :] - rects[..., 2, :], axis=-1) / 2
        gap = np.linalg.norm(centres[:, i] - centres[:, j], axis=-1) - reach[:, i] - reach[:, j]
        t, p = np.nonzero(gap <= within_m)
        pi, pj = i[p], j[p]
        capsule = _capsule_gap(behind[t, pi], ahead[t, pi], behind[t, pj], ahead[t, pj],
                               g.half_width_m[pi] + g.half_width_m[pj])
        near = capsule <= within_m
        if np.any(near):
            t, pi, pj = t[near], pi[near], pj[near]
            best = min(best, float(rect_reference.signed_distances(rects[t, pi], rects[t, pj]).min()))
    return best


@pytest.fixture(scope="module")
def termination(dragon):
    return find_termination(dragon, Scenario(margin_m=MARGIN_M))


def test_the_margin_is_a_scenario_flag_from_0_to_1_m():
    import argparse

    parser = argparse.ArgumentParser()
    add_scenario_flags(parser)
    assert scenario_from_args(parser.parse_args([])).margin_m == 0.0
    assert scenario_from_args(parser.parse_args(["--margin", "0.1"])).margin_m == 0.1
    Scenario(margin_m=1.0).validate()
    for bad in (-0.01, 1.01):
        with pytest.raises(ScenarioError, match="--margin must be between 0 and 1 m"):
            Scenario(margin_m=bad).validate()


def test_margin_0_gives_the_answers_without_it_to_the_bit(dragon, answers):
    zero = Scenario(margin_m=0.0)
    term = find_termination(dragon, zero)
    assert term.time_s == answers(2).detail.time_s and term.benches == answers(2).detail.benches
    assert abs(term.time_s - 412.473838) <= 5e-7
    assert term.summary() == {"termination_time_s": term.time_s, "benches": [1, 9]}
    pitch = find_min_pitch(dragon, zero)
    assert pitch.pitch_m == answers(3).detail.pitch_m and abs(pitch.pitch_m - 0.450337) <= 5e-7
    assert pitch.summary() == {"min_pitch_m": pitch.pitch_m}
    check = check_turn(dragon, zero)
    assert check == check_turn(dragon, Scenario()) and "margin_m" not in check.summary()


def test_question_2_ends_when_the_clearance_first_drops_to_the_margin(dragon, answers, termination):
    assert termination.time_s < answers(2).detail.time_s
    assert termination.summary()["margin_m"] == MARGIN_M
    assert termination.contact_words == "comes within 0.1 m of"
    # The exact rectangles of the named pair are the margin apart then, and no pair is nearer.
    xy = termination.state.xy_m[:, 0]
    assert _pair_distance(dragon.geometry, xy, termination.benches) == pytest.approx(MARGIN_M, abs=1e-6)
    assert _clearance(dragon.geometry, xy) == pytest.approx(MARGIN_M, abs=1e-6)
    # Before it, every 0.5 s and densely just before it, no pair comes within the margin.
    coil = CoilIn(dragon.geometry, Scenario(margin_m=MARGIN_M))
    t = termination.time_s
    times = np.concatenate((np.arange(0.0, t, 0.5), t - np.geomspace(0.3, 1e-6, 40)))
    assert _closest_over(dragon.geometry, coil, times, 2 * MARGIN_M) >= MARGIN_M - 1e-9


@pytest.mark.slow
def test_a_margin_of_1_m_reaches_past_mujocos_distance_cap(dragon):
    """At 1 m the margin is MuJoCo's default cap on a pair distance: the scans raise the cap by the margin."""
    scenario = Scenario(pitch_m=1.5, margin_m=1.0)
    found = find_termination(dragon, scenario)
    xy = found.state.xy_m[:, 0]
    assert _pair_distance(dragon.geometry, xy, found.benches) == pytest.approx(1.0, abs=1e-6)
    coil = CoilIn(dragon.geometry, scenario)
    times = np.concatenate((np.arange(0.0, found.time_s, 1.0), found.time_s - np.geomspace(0.3, 1e-6, 20)))
    assert _closest_over(dragon.geometry, coil, times, 1.1) >= 1.0 - 1e-9


@pytest.mark.slow
def test_question_3_keeps_the_margin_to_the_turn_circle(dragon, answers):
    scenario = Scenario(margin_m=MARGIN_M)
    found = find_min_pitch(dragon, scenario)
    assert found.pitch_m > answers(3).detail.pitch_m
    assert found.summary() == {"min_pitch_m": found.pitch_m, "margin_m": MARGIN_M}
    assert found.clearance_m == pytest.approx(MARGIN_M, abs=1e-8)
    coil = CoilIn(dragon.geometry, dataclasses.replace(scenario, pitch_m=found.pitch_m))
    xy = coil.states(np.array([found.time_s])).xy_m[:, 0]
    assert _pair_distance(dragon.geometry, xy, found.benches) == pytest.approx(MARGIN_M, abs=1e-6)
    # On the way to the turn circle no pair comes within the margin (every 0.5 s and at the critical moment).
    times = np.append(np.arange(0.0, found.end_time_s, 0.5), found.end_time_s)
    assert _closest_over(dragon.geometry, coil, times, 2 * MARGIN_M) >= MARGIN_M - 1e-9
    # A little below the pitch the margin is broken: the exact rectangles show it at the critical moment.
    below = CoilIn(dragon.geometry, dataclasses.replace(scenario, pitch_m=found.pitch_m - 1e-4))
    xy = below.states(np.array([found.time_s])).xy_m[:, 0]
    assert _pair_distance(dragon.geometry, xy, found.benches) < MARGIN_M


def test_a_turn_is_feasible_only_with_the_margin_kept_all_the_way(dragon):
    kept = check_turn(dragon, Scenario(margin_m=0.25))
    assert kept.min_clearance_m == pytest.approx(TURN_CLEARANCE_M, abs=5e-7)
    assert kept.summary()["margin_m"] == 0.25 and kept.summary()["feasible"] is True
    with pytest.raises(TurnInfeasibleError, match=r"margin is 0\.3 m, --margin") as refused:
        check_turn(dragon, Scenario(margin_m=0.3))
    err = refused.value
    assert err.reason == "margin" and (err.bench, err.other_bench) == kept.min_clearance_benches
    assert err.time_s == pytest.approx(kept.min_clearance_time_s, abs=1e-9)


def test_the_whole_dragon_scan_of_the_turn_finds_where_the_margin_is_first_broken(dragon):
    """The scan that decides a turn whose front benches' proof does not hold, with a margin: its first event
    is where the clearance first drops to the margin (exact rectangles), and before it none is nearer."""
    motion = unit_speed_motion(dragon.geometry, Scenario())
    start, end = scan_window_m(motion)
    found = CoilScan(dragon, motion, margin_m=0.285).scan(start, end)
    contact = found.contact
    assert contact is not None and contact.distance_m == pytest.approx(0.285, abs=1e-9)
    xy = motion.states(np.array([contact.time_s])).xy_m[:, 0]
    assert _clearance(dragon.geometry, xy) == pytest.approx(0.285, abs=1e-6)
    times = np.concatenate((np.arange(start, contact.time_s, 0.5), contact.time_s - np.geomspace(0.3, 1e-6, 20)))
    assert _closest_over(dragon.geometry, motion, times, 0.3) >= 0.285 - 1e-9


def test_question_5_is_not_asked_of_a_turn_that_breaks_the_margin(dragon):
    answer = api.question5(dragon, Scenario(margin_m=0.3))
    assert not answer.answered and "max_head_speed_mps" not in answer.summary
    assert answer.summary["status"] == "infeasible" and answer.summary["kind"] == "margin"
    assert isinstance(answer.detail, TurnInfeasibleError) and "margin is 0.3 m" in answer.summary["reason"]
