"""Editing the model by hand: one class edit reaches every bench of its kind, the tail included, in what
collides and in what is seen, as plain MuJoCo compiles the staged scene (render/scene.xml): nothing is
patched when the model is loaded."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from conftest import DEFAULT_MODEL, REPO
from dragon_mj.model import design as model_design
from dragon_mj.model.generate import bench_names
from dragon_mj.model.readback import read_geometry

STAGE = REPO / "render" / "stage.xml"
NAMES = bench_names(223)


def _edit_class(text: str, cls: str, old: str, new: str) -> str:
    """``text`` with ``old`` replaced by ``new`` inside ``<default class="cls">`` (its own element only)."""
    start = text.index(f'<default class="{cls}">')
    end = text.index("/>", start)
    assert old in text[start:end], (cls, text[start:end])
    return text[:start] + text[start:end].replace(old, new) + text[end:]


def _scene(tmp_path, text: str) -> mujoco.MjModel:
    """The edited model on the stage, compiled as ``python -m mujoco.viewer --mjcf render/scene.xml`` would:
    a scene file that includes the model, then the stage."""
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "bench_dragon.xml").write_text(text)
    (tmp_path / "render").mkdir()
    scene = (REPO / "render" / "scene.xml").read_text().replace('<include file="stage.xml" />',
                                                                 f'<include file="{STAGE}" />')
    assert '<include file="../models/bench_dragon.xml" />' in scene
    (tmp_path / "render" / "scene.xml").write_text(scene)
    return mujoco.MjModel.from_xml_path(str(tmp_path / "render" / "scene.xml"))


def _sizes(model: mujoco.MjModel, part: str) -> np.ndarray:
    return np.array([model.geom(f"{name}_{part}").size for name in NAMES])


def test_the_shipped_scene_shows_the_boards_as_they_collide(tmp_path):
    model = _scene(tmp_path, DEFAULT_MODEL.read_text())
    looks, boards = _sizes(model, "look"), _sizes(model, "board")
    np.testing.assert_array_equal(looks[:, :2], boards[:, :2])
    assert model.ngeom == 2 * len(NAMES) + 1  # a board and a look per bench, and the floor: no handle geoms


def test_one_width_edit_of_the_body_classes_reaches_body_and_tail(tmp_path):
    text = DEFAULT_MODEL.read_text()
    text = _edit_class(text, "segment_board", 'size="1.1 0.15 1"', 'size="1.1 0.1 1"')
    text = _edit_class(text, "segment_look", 'size="1.1 0.15 0.02"', 'size="1.1 0.1 0.02"')
    model = _scene(tmp_path, text)
    looks, boards = _sizes(model, "look"), _sizes(model, "board")
    np.testing.assert_array_equal(looks[1:, 1], 0.1)  # body benches and tail, as seen
    np.testing.assert_array_equal(boards[1:, 1], 0.1)  # and as they collide
    assert looks[0, 1] == boards[0, 1] == 0.15  # the head has its own classes
    np.testing.assert_array_equal(looks[:, 2], 0.02)
    np.testing.assert_array_equal(boards[:, 2], 1.0)
    assert read_geometry(model).half_width_m[1:].tolist() == [0.1] * (len(NAMES) - 1)


def test_the_look_class_alone_changes_what_is_seen_only(tmp_path):
    text = _edit_class(DEFAULT_MODEL.read_text(), "segment_look", 'size="1.1 0.15 0.02"', 'size="1.1 0.05 0.02"')
    model = _scene(tmp_path, text)
    np.testing.assert_array_equal(_sizes(model, "look")[1:, 1], 0.05)
    np.testing.assert_array_equal(_sizes(model, "board")[1:, 1], 0.15)
    # The tail keeps its own colour: its look class sits under the body benches' and holds only that.
    assert model.geom_rgba[model.geom("tail_look").id].tolist() != model.geom_rgba[model.geom("body_001_look").id].tolist()


def test_one_length_edit_of_the_body_classes_reaches_body_and_tail(tmp_path):
    text = DEFAULT_MODEL.read_text()
    for cls, old, new in (("segment_board", 'size="1.1 0.15 1"', 'size="1.2 0.15 1"'),
                          ("segment_look", 'size="1.1 0.15 0.02"', 'size="1.2 0.15 0.02"'),
                          ("segment_front", 'pos="0.825 0 0"', 'pos="0.925 0 0"'),
                          ("segment_rear", 'pos="-0.825 0 0"', 'pos="-0.925 0 0"')):
        text = _edit_class(text, cls, old, new)
    model = _scene(tmp_path, text)
    np.testing.assert_array_equal(_sizes(model, "look")[1:, 0], 1.2)
    np.testing.assert_array_equal(_sizes(model, "board")[1:, 0], 1.2)
    geometry = read_geometry(model)
    np.testing.assert_allclose(geometry.handle_distance_m[1:], 1.85, atol=1e-12)
    np.testing.assert_allclose(geometry.front_reach_m[1:], 0.275, atol=1e-12)
    # The handles are the sites themselves: they moved with the classes.
    for name in NAMES[1:]:
        assert model.site(f"{name}_front").pos[0] == pytest.approx(0.925)
        assert model.site(f"{name}_rear").pos[0] == pytest.approx(-0.925)


def test_the_renders_leave_out_the_handles_by_the_group_the_generator_gives_them():
    from dragon_mj.outputs.render import cameras

    assert cameras.HANDLE_GROUP == model_design.HANDLE_GROUP
    model = mujoco.MjModel.from_xml_path(str(DEFAULT_MODEL))
    handles = [model.site(f"{name}_{end}").id for name in NAMES for end in ("front", "rear")]
    assert set(model.site_group[handles].tolist()) == {model_design.HANDLE_GROUP}
    assert model.site_group[model.site("head_mocap_site").id] != model_design.HANDLE_GROUP
    assert cameras.scene_option(handles=False).sitegroup[model_design.HANDLE_GROUP] == 0
    assert cameras.scene_option(handles=True).sitegroup[model_design.HANDLE_GROUP] == 1
