"""The viewer's smallest-clearance readout is exact at every frame (issue 25, point 7): it equals the smallest
mj_geomDistance over every non-neighbour pair, including the moments where it once said "> 0.100 m"."""

from __future__ import annotations

import numpy as np
import pytest

from dragon_mj.cli.view import READOUT_REACH_M, Stage, build_parser


@pytest.fixture(scope="module")
def stage():
    return Stage(build_parser().parse_args(["--scene", "coil"]))


@pytest.mark.parametrize("time_s", [370.0, 385.0, 392.24, 395.0, 400.0, 412.0])
def test_the_readout_is_the_smallest_geom_distance(stage, time_s):
    shown = stage.pose(time_s)["clearance"]
    sim, n = stage.sim, stage.sim.geometry.benches
    exact = min((sim.pair_distance(i, j, READOUT_REACH_M), (i, j)) for i in range(n) for j in range(i + 2, n))
    assert exact[0] < READOUT_REACH_M                      # a pair is near at each of these moments
    assert shown.benches == exact[1] and shown.distance_m == pytest.approx(exact[0], abs=1e-9)


def test_a_fresh_driver_lists_every_pair_within_its_detection_distance(dragon):
    """The cause: the collision oracle's probes had kept gaps of their own, so a driver not yet given a
    detection distance listed pairs within about half the one it reported."""
    from dragon_mj.kinematics.coil import CoilIn
    from dragon_mj.scenario import Scenario

    fresh = type(dragon)(dragon.model)
    state = CoilIn(fresh.geometry, Scenario()).states(np.array([392.24]))
    fresh.set_handles(state.xy_m[:, 0])
    fresh.collide()
    shown, n = fresh.clearance(), fresh.geometry.benches
    exact = min((fresh.pair_distance(i, j, shown.detection_m), (i, j)) for i in range(n) for j in range(i + 2, n))
    assert exact[0] < shown.detection_m and shown.benches == exact[1]
    assert shown.distance_m == pytest.approx(exact[0], abs=1e-9)
