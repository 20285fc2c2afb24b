"""The MuJoCo driver against independent references: distances, handle kinematics, equalities."""

from __future__ import annotations

import numpy as np
import pytest

from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.scenario import Scenario
from reference.rectangles import bench_corners, signed_distance


def _place_two(dragon, i: int, j: int, pose_i, pose_j) -> tuple[np.ndarray, np.ndarray]:
    """Pose benches i and j (front handle xy, axis angle) and every other bench far away; their corners."""
    g = dragon.geometry
    xy = np.column_stack((np.arange(g.handles) * 10.0 + 1000.0, np.full(g.handles, 1000.0)))
    corners = []
    for k, (front, angle) in ((i, pose_i), (j, pose_j)):
        u = np.array([np.cos(angle), np.sin(angle)])
        xy[k] = front
        xy[k + 1] = front - g.handle_distance_m[k] * u
        corners.append(bench_corners(front, angle, g.front_reach_m[k], g.rear_reach_m[k], g.handle_distance_m[k],
                                     g.half_width_m[k]))
    dragon.set_handles(xy)
    return corners[0], corners[1]


def _random_pairs(rng, count: int, lo: float, hi: float, dragon):
    """Random placements of bench pairs whose exact signed distance lies in [lo, hi] (m)."""
    out = []
    while len(out) < count:
        i = int(rng.choice([0, 3, 10]))
        j = int(rng.choice([i + 2, i + 5, dragon.geometry.benches - 1]))
        pose_i = (rng.uniform(-1, 1, 2), rng.uniform(-np.pi, np.pi))
        pose_j = (rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi))
        a, b = _place_two(dragon, i, j, pose_i, pose_j)
        exact = signed_distance(a, b)
        if lo <= exact <= hi:
            out.append((i, j, pose_i, pose_j, exact))
    return out


def test_signed_distances_match_the_exact_rectangle_test(dragon):
    rng = np.random.default_rng(7)
    worst = 0.0
    for i, j, pose_i, pose_j, exact in _random_pairs(rng, 300, -0.03, 0.4, dragon):
        _place_two(dragon, i, j, pose_i, pose_j)
        by_distance = dragon.pair_distance(i, j, distmax_m=1.0)
        dragon.set_detection_distance(0.5)
        dragon.collide()
        listed = dragon.contacts()
        row = np.flatnonzero((listed.benches[:, 0] == i) & (listed.benches[:, 1] == j))
        assert row.size == 1, "a pair within the detection distance must be listed once"
        worst = max(worst, abs(by_distance - exact), abs(listed.distance_m[row[0]] - exact))
    assert worst < 1e-9


def _closest_features_are_two_corners(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether the nearest points of two disjoint rectangles are a corner of each."""
    best, corner = np.inf, False
    for p_set, q_set in ((a, b), (b, a)):
        for p in p_set:
            for k in range(4):
                q0, q1 = q_set[k], q_set[(k + 1) % 4]
                w = np.dot(p - q0, q1 - q0) / np.dot(q1 - q0, q1 - q0)
                d = np.linalg.norm(p - (q0 + np.clip(w, 0, 1) * (q1 - q0)))
                if d < best - 1e-12:
                    best, corner = d, not 1e-9 < w < 1 - 1e-9
    return corner


def test_box_contact_buffer_is_exact_for_a_corner_against_a_side_only(dragon):
    """MuJoCo's box-box collider: exact when a corner faces a side, unreliable corner to corner.

    This is why :meth:`DragonSim.collide` lists pairs through enclosing capsules.
    """
    rng = np.random.default_rng(3)
    corner_pairs, corner_wrong = 0, 0
    for i, j, pose_i, pose_j, exact in _random_pairs(rng, 200, 0.0, 0.4, dragon):
        a, b = _place_two(dragon, i, j, pose_i, pose_j)
        dragon.set_detection_distance(0.5)
        listed = dragon.box_contacts()
        row = np.flatnonzero((listed.benches[:, 0] == i) & (listed.benches[:, 1] == j))
        right = row.size == 1 and abs(listed.distance_m[row[0]] - exact) < 1e-9
        if _closest_features_are_two_corners(a, b):
            corner_pairs += 1
            corner_wrong += not right
        else:
            assert right
    assert corner_pairs > 0 and corner_wrong > 0


def test_deep_overlaps_agree_in_sign(dragon):
    rng = np.random.default_rng(11)
    for i, j, pose_i, pose_j, exact in _random_pairs(rng, 100, -0.6, -0.03, dragon):
        _place_two(dragon, i, j, pose_i, pose_j)
        assert dragon.pair_distance(i, j) < 0


def test_detection_distance_and_neighbours(dragon):
    g = dragon.geometry
    # Bench 5 parallel to bench 2, 0.05 m from its side.
    gap = 0.05
    _place_two(dragon, 2, 5, (np.zeros(2), 0.0),
               (np.array([0.0, 2 * g.half_width_m[2] + gap]), 0.0))
    for detection, listed in ((gap + 0.01, True), (gap - 0.01, False)):
        dragon.set_detection_distance(detection)
        dragon.collide()
        found = dragon.contacts()
        assert found.detection_m == pytest.approx(detection)
        assert bool((found.benches == (2, 5)).all(axis=1).any()) is listed
        assert np.all(found.distance_m < detection)
        clearance = dragon.clearance()
        assert clearance.detection_m == pytest.approx(detection)
        assert clearance.distance_m == (found.distance_m[0] if found.distance_m.size else clearance.detection_m)


def test_contact_buffer_skips_neighbours_and_agrees_with_pair_distance(dragon):
    coil = CoilIn(dragon.geometry, Scenario())
    state = coil.states(np.array([400.0]))
    dragon.set_handles(state.xy_m[:, 0])
    dragon.set_detection_distance(0.12)
    dragon.collide()
    found = dragon.contacts()
    assert found.benches.shape[0] > 5
    assert np.all(found.benches[:, 1] - found.benches[:, 0] >= 2)
    assert np.all(np.diff(found.distance_m) >= 0)
    for (i, j), d in zip(found.benches, found.distance_m):
        assert dragon.pair_distance(int(i), int(j)) == pytest.approx(d, abs=1e-12)


@pytest.mark.parametrize("time_s", [0.0, 150.0, 300.0, 412.0])
def test_handle_positions_and_velocities_read_back(dragon, time_s):
    coil = CoilIn(dragon.geometry, Scenario())
    state = coil.states(np.array([time_s]))
    _, _, dx, dy = coil.path.frame_at(state.u[:, 0])
    velocity = np.column_stack((dx, dy)) / np.hypot(dx, dy)[:, None] * state.speed_mps[:, :1]
    dragon.set_handles(state.xy_m[:, 0], velocity)
    assert np.max(np.abs(dragon.handle_positions() - state.xy_m[:, 0])) < 1e-9
    read = dragon.handle_velocities()
    assert np.max(np.abs(read - velocity)) < 1e-9
    assert np.max(np.abs(np.hypot(read[:, 0], read[:, 1]) - state.speed_mps[:, 0])) < 1e-9


def test_equality_residuals_vanish(dragon):
    coil = CoilIn(dragon.geometry, Scenario())
    state = coil.states(np.array([200.0]))
    dragon.set_handles(state.xy_m[:, 0])
    residuals = dragon.equality_residuals()
    assert residuals.connect_m.shape == (dragon.geometry.benches - 1, 3)
    assert residuals.weld.shape == (6,)
    assert residuals.max_abs() < 1e-12


def test_equality_residuals_see_a_broken_link(dragon):
    coil = CoilIn(dragon.geometry, Scenario())
    state = coil.states(np.array([200.0]))
    xy = state.xy_m[:, 0].copy()
    poses = dragon.bench_poses(xy[:, None])
    dragon.set_pose(poses)
    dragon.data.qpos[dragon._qpos[5]] += 0.01          # slide bench 5 by 1 cm along x
    residuals = dragon.equality_residuals()
    assert np.abs(residuals.connect_m[4]).max() == pytest.approx(0.01, abs=1e-12)
    assert np.abs(residuals.connect_m[5]).max() == pytest.approx(0.01, abs=1e-12)
    assert np.abs(np.delete(residuals.connect_m, [4, 5], axis=0)).max() < 1e-12


def test_boards_model_distances_equal_the_full_model(dragon):
    coil = CoilIn(dragon.geometry, Scenario())
    state = coil.states(np.array([300.0, 412.4]))
    poses = dragon.bench_poses(state.xy_m)
    for k in range(2):
        dragon.set_pose(poses, k)
        dragon.set_board_pose(poses, k)
        for i, j in ((0, 8), (0, 11), (5, 20), (30, 60), (1, 222)):
            assert dragon.board_distance(i, j) == pytest.approx(dragon.pair_distance(i, j), abs=1e-12)


def test_the_probe_is_posed_as_free_joints_would_pose_it(dragon):
    # The oracle's probe bodies sit on a slide joint held at 0 and are posed through body_pos/body_quat
    # (dragon_mj.driver.oracle_models): bench k is body k + 1 and geom k, and each capsule lands where a free
    # joint with the same coordinates puts it, to the bit.
    import mujoco
    oracle = dragon.oracle
    names = dragon.geometry.names
    assert [oracle.model.body(k + 1).name for k in range(len(names))] == list(names)
    assert [oracle.model.geom(k).name for k in range(len(names))] == [f"{n}_probe" for n in names]
    assert [oracle.boards.geom(k).name for k in range(len(names))] == [f"{n}_board" for n in names]
    coil = CoilIn(dragon.geometry, Scenario())
    dragon.set_pose(dragon.bench_poses(coil.states(np.array([412.4])).xy_m))
    dragon.collide()
    free = oracle._spec.copy()
    for body in free.worldbody.bodies:
        free.delete(body.joints[0])
        body.add_freejoint()
    model = free.compile()
    data = mujoco.MjData(model)
    data.qpos[:] = dragon._free_qpos.reshape(-1)
    mujoco.mj_kinematics(model, data)
    assert data.geom_xpos.tobytes() == oracle.data.geom_xpos.tobytes()
    assert data.geom_xmat.tobytes() == oracle.data.geom_xmat.tobytes()


@pytest.mark.parametrize("benches", [("body_100",), "all"])
def test_a_bench_on_a_free_joint_is_refused_in_one_line(tmp_path, benches):
    # Models of an earlier version moved each bench on a free joint; a bench is now slide x, slide y, hinge z.
    import re

    from conftest import DEFAULT_MODEL
    from dragon_mj.driver.sim import DragonSim
    from dragon_mj.model.readback import ModelError

    text = DEFAULT_MODEL.read_text()
    names = r"\w+" if benches == "all" else "|".join(benches)
    free = re.sub(rf'<joint name="({names})_x"[^>]*/>\s*<joint name="\1_y"[^>]*/>\s*<joint name="\1_yaw"[^>]*/>',
                  r'<freejoint name="\1_free" />', text)
    assert free != text
    path = tmp_path / "free.xml"
    path.write_text(free)
    with pytest.raises(ModelError) as caught:
        DragonSim.from_xml_path(path)
    message = str(caught.value)
    assert "\n" not in message and "free joint" in message
    assert ("bench body_100 " in message) if benches != "all" else ("bench head " in message)
