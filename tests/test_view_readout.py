"""The viewer's smallest-clearance readout is exact at every frame (issue 25, point 7): it equals the smallest
mj_geomDistance over every non-neighbour pair, including the moments where it once said "> 0.100 m"."""

from __future__ import annotations

import mujoco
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
