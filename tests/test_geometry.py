"""Geometry read back from the model, and its validation."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from conftest import DEFAULT_MODEL
from dragon_mj.model.readback import ModelError, read_geometry


def test_default_dragon_matches_the_problem(default_model):
    g = read_geometry(default_model)
    assert g.benches == 223 and g.handles == 224
    assert g.handle_distance_m[0] == pytest.approx(2.86, abs=1e-12)
    np.testing.assert_allclose(g.handle_distance_m[1:], 1.65, atol=1e-12)
    np.testing.assert_allclose(g.front_reach_m, 0.275, atol=1e-12)
    np.testing.assert_allclose(g.rear_reach_m, 0.275, atol=1e-12)
    np.testing.assert_allclose(g.half_width_m, 0.15, atol=1e-12)


def test_a_missing_site_names_the_bench():
    text = DEFAULT_MODEL.read_text().replace('"body_017_rear"', '"body_017_back"')
    with pytest.raises(ModelError, match="body_017.*body_017_rear"):
        read_geometry(mujoco.MjModel.from_xml_string(text))


def test_a_board_that_does_not_contain_its_handles_names_the_bench():
    text = DEFAULT_MODEL.read_text().replace(
        '<geom name="body_042_board" class="segment_board" />',
        '<geom name="body_042_board" class="segment_board" size="0.7 0.15 1" />')
    with pytest.raises(ModelError, match="body_042.*does not contain its handles"):
        read_geometry(mujoco.MjModel.from_xml_string(text))


def test_a_non_positive_size_names_the_bench(default_model):
    m = mujoco.MjModel.from_xml_path(str(DEFAULT_MODEL))
    m.geom_size[m.geom("tail_board").id, 1] = 0.0
    with pytest.raises(ModelError, match="tail.*non-positive"):
        read_geometry(m)


def test_a_hand_edit_of_one_bench_is_read():
    text = DEFAULT_MODEL.read_text().replace(
        '<site name="body_100_rear" class="segment_rear" />', '<site name="body_100_rear" class="segment_rear" pos="-0.725 0 0" />')
    g = read_geometry(mujoco.MjModel.from_xml_string(text))
    assert g.handle_distance_m[100] == pytest.approx(1.55, abs=1e-12)
    assert g.rear_reach_m[100] == pytest.approx(0.375, abs=1e-12)
    assert g.handle_distance_m[99] == pytest.approx(1.65, abs=1e-12)


def _same_geometry(a, b):
    for field in ("body_ids", "handle_distance_m", "front_reach_m", "rear_reach_m", "half_width_m"):
        x, y = getattr(a, field), getattr(b, field)
        assert x.dtype == y.dtype and x.tobytes() == y.tobytes(), field


@pytest.mark.parametrize("edit", [
    None,
    # body_005's handles along y, its board turned to match: still read all at once.
    ("body_005", '<site name="body_005_front" class="segment_front" pos="0 0.825 0" />'
                 '<site name="body_005_rear" class="segment_rear" pos="0 -0.825 0" />',
     'size="0.15 1.1 1"'),
    # body_006's board rotated a quarter turn: read bench by bench.
    ("body_006", '<site name="body_006_front" class="segment_front" pos="0 0.825 0" />'
                 '<site name="body_006_rear" class="segment_rear" pos="0 -0.825 0" />',
     'euler="0 0 1.5707963267948966"'),
])
def test_all_benches_at_once_read_the_bench_by_bench_numbers(edit):
    # read_geometry reads unrotated, axis-aligned benches all at once; the numbers are the loop's to the bit.
    from dragon_mj.model.readback import _aligned_geometry, _checked_geometry, bench_order
    text = DEFAULT_MODEL.read_text()
    if edit is not None:
        bench, sites, board = edit
        text = text.replace(f'<site name="{bench}_front" class="segment_front" />', "")
        text = text.replace(f'<site name="{bench}_rear" class="segment_rear" />', sites)
        text = text.replace(f'<geom name="{bench}_board" class="segment_board" />',
                            f'<geom name="{bench}_board" class="segment_board" {board} />')
    m = mujoco.MjModel.from_xml_string(text)
    names = bench_order(m)
    fast, checked = _aligned_geometry(m, names), _checked_geometry(m, names)
    assert (fast is None) == (edit is not None and "euler" in edit[2])
    _same_geometry(read_geometry(m), checked)
    if fast is not None:
        _same_geometry(fast, checked)
    np.testing.assert_allclose(checked.handle_distance_m[5:7], 1.65, atol=1e-12)


def test_a_board_rectangle_from_its_handles_is_the_rotated_board():
    from dragon_mj.kinematics.benches import board_corners, board_frame

    rng = np.random.default_rng(3)
    front = rng.uniform(-5.0, 5.0, (50, 2))
    angle = rng.uniform(-np.pi, np.pi, 50)
    d, fr, rr, hw = 1.65, 0.275, 0.3, 0.15
    rear = front - d * np.column_stack((np.cos(angle), np.sin(angle)))
    unit, length = board_frame(front, rear)
    np.testing.assert_allclose(length, d, rtol=1e-14)
    corners = board_corners(front, rear, unit, fr, rr, hw)
    # The same rectangle built in the board's own frame (rear handle at the origin, axis along x), then turned.
    local = np.array([[-rr, -hw], [d + fr, -hw], [d + fr, hw], [-rr, hw]])
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    expected = np.stack((rear[:, None, 0] + c * local[:, 0] - s * local[:, 1],
                         rear[:, None, 1] + s * local[:, 0] + c * local[:, 1]), axis=-1)
    np.testing.assert_allclose(corners, expected, atol=1e-12)
