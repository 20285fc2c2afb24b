"""The front clearance's directional cones (dragon_mj.proofs.probe): a pair's distance stays above their bound
everywhere between two measured moments, checked densely with MuJoCo's own distances."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reference.rectangles import bench_corners, signed_distance
from dragon_mj.scenario import Scenario
from dragon_mj.proofs import probe
from dragon_mj.proofs.front_bounds import (DISTMAX_M, FrontKinematics, benches_near_fronts, cones_bound, front_pairs,
                                           witness_separation)
from dragon_mj.kinematics.turn_window import scan_window_m, unit_speed_motion
from dragon_mj.questions.turnaround import scan_horizon_s


@pytest.fixture(scope="module")
def turn(dragon):
    motion = unit_speed_motion(dragon.geometry, Scenario())
    start, end = scan_window_m(motion)
    horizon = scan_horizon_s(motion, start, end)
    benches = benches_near_fronts(motion, start, horizon, 2)
    grid = np.linspace(start, horizon, max(2, int(np.ceil((horizon - start) / probe.GRID_STEP_S)) + 1))
    state = motion.states(grid, benches=benches)
    return motion, benches, grid, FrontKinematics(dragon.geometry, state)


def _measured(dragon, motion, benches, i, j, t):
    """Distance, separation and witness components of boards i, j at moment t, as front_clearance measures."""
    sim = dragon.front(benches)
    st = motion.states(np.array([t]), benches=benches)
    sim.set_board_pose(sim.bench_poses(st.xy_m), 0)
    d = sim.board_distance(i, j, DISTMAX_M)
    handles = np.stack([st.xy_m[b, 0] for b in (i, i + 1, j, j + 1)])[:, None]
    extra = witness_separation(dragon.geometry, np.array([i]), np.array([j]), handles,
                               sim.board_fromto[None].copy(), np.array([d]))
    return d, extra[:, 0], st


def test_the_separation_is_a_lower_bound_that_the_witness_direction_makes_exact(dragon, turn):
    motion, benches, grid, kin = turn
    rng = np.random.default_rng(4)
    pi, pj = front_pairs(benches, 2)
    near = np.argwhere(kin.capsule_bound(pi[:, None], pj[:, None], np.arange(grid.size)[None, :]) < 0.5)
    checked = 0
    for p, k in near[rng.choice(len(near), 40, replace=False)]:
        i, j, t = int(pi[p]), int(pj[p]), float(grid[k] + rng.uniform(-0.1, 0.1))
        d, (sep, *_), st = _measured(dragon, motion, benches, i, j, t)
        if not 0 < d < DISTMAX_M:
            continue
        g, xy = dragon.geometry, st.xy_m[:, 0]
        a, b = (bench_corners(xy[k], math.atan2(*(xy[k] - xy[k + 1])[::-1]), g.front_reach_m[k], g.rear_reach_m[k],
                              g.handle_distance_m[k], g.half_width_m[k]) for k in (i, j))
        assert abs(d - signed_distance(a, b)) < 1e-9
        assert d - 1e-8 <= sep + 1e-9 <= d + 1e-12           # the witness direction: the separation is the distance
        checked += 1
    assert checked > 10


def test_between_two_measured_moments_the_distance_stays_above_the_cones(dragon, turn):
    motion, benches, grid, kin = turn
    rng = np.random.default_rng(8)
    pi, pj = front_pairs(benches, 2)
    cols = np.arange(grid.size)
    near = np.argwhere(kin.capsule_bound(pi[:, None], pj[:, None], cols[None, :]) < 0.5)
    checked, better = 0, 0
    for row in near[rng.choice(len(near), 40, replace=False)]:
        p, k = int(row[0]), int(min(row[1], grid.size - 2))
        i, j = int(pi[p]), int(pj[p])
        ends = [kin.rate_parts(np.array([i]), np.array([j]), np.array([c]))[:, 0] for c in (k, k + 1)]
        top = np.maximum(*ends)
        comp = top[[0, 1, 3, 4]] + probe.RATE_ALLOWANCE * top[[2, 2, 5, 5]]
        lo, hi = np.sort(rng.uniform(grid[k], grid[k + 1], 2))
        cones, distances = [], []
        for t in (lo, hi):
            d, (sep, il, ia, jl, ja), _ = _measured(dragon, motion, benches, i, j, t)
            if not 0 < d < DISTMAX_M:
                break
            cones.append((sep, min(comp[0] * jl + comp[1] * ja, comp[2] * il + comp[3] * ia)))
            distances.append(d)
        if len(cones) < 2:
            continue
        whole = (1 + probe.RATE_ALLOWANCE) * max(kin.rate(np.array([i]), np.array([j]), np.array([c]))[0]
                                                 for c in (k, k + 1))
        old = 0.5 * (sum(distances) - whole * (hi - lo))           # the whole rate's symmetric bound
        bound = float(cones_bound(np.array(cones[0][0]), np.array(cones[0][1]), np.array(cones[1][0]),
                                  np.array(cones[1][1]), np.array(hi - lo)))
        fine = np.linspace(lo, hi, 33)
        truth = min(_measured(dragon, motion, benches, i, j, float(t))[0] for t in fine)
        assert truth >= bound - 1e-12, (i, j, lo, hi, truth, bound)
        checked += 1
        better += bound > old
    assert checked >= 20 and better > checked / 2             # the directional cones are the tighter


def test_the_cones_lower_bound_formula():
    # Two ends 1 s apart, separations 0.3 and 0.2 m, slopes 0.1 and 0.2 m/s: the cones would cross at
    # x = (0.3 - 0.2 + 0.2) / 0.3 = 1 s, the far end, so the bound is 0.3 - 0.1 * 1 = 0.2 m.
    assert float(cones_bound(np.array(0.3), np.array(0.1), np.array(0.2), np.array(0.2), np.array(1.0))) == \
        pytest.approx(0.2)
    # Equal slopes: the old symmetric formula, (d_lo + d_hi - R h) / 2.
    assert float(cones_bound(np.array(0.3), np.array(0.2), np.array(0.25), np.array(0.2), np.array(0.5))) == \
        pytest.approx((0.3 + 0.25 - 0.2 * 0.5) / 2)
    # An end without a cone: the other's alone, taken at the far end.
    assert float(cones_bound(np.array(-np.inf), np.array(np.inf), np.array(0.25), np.array(0.2),
                             np.array(0.5))) == pytest.approx(0.25 - 0.1)
    assert float(cones_bound(np.array(-np.inf), np.array(np.inf), np.array(-np.inf), np.array(np.inf),
                             np.array(0.5))) < -1e20
