"""Long dragon files are parsed in chunks (dragon_mj.model.chunked_xml) to the model MuJoCo's parser makes, byte for byte."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from dragon_mj.model.chunked_xml import MIN_BODIES, spec_from_xml
from dragon_mj.model.readback import ModelError
from dragon_mj.model.loading import load_model, model_from_text
from dragon_mj.model.generate import DragonDesign, model_text

BENCHES = 700


def _mjb(model: mujoco.MjModel) -> bytes:
    """The model as MuJoCo saves it (every number, name and size)."""
    buffer = np.zeros(mujoco.mj_sizeModel(model), dtype=np.uint8)
    mujoco.mj_saveModel(model, None, buffer)
    return buffer.tobytes()


@pytest.fixture(scope="module")
def long_text() -> str:
    return model_text(DragonDesign(benches=BENCHES))


def _edits(text: str) -> list[str]:
    """Hand edits of the long dragon: a bench's site, another's classes, a comment, non-ASCII names."""
    moved = text.replace('<site name="body_100_rear" class="segment_rear" />',
                         '<site name="body_100_rear" class="segment_rear" pos="-0.725 0 0" />')
    classes = text.replace('<geom name="body_300_board" class="segment_board" />',
                           '<geom name="body_300_board" class="head_board" margin="0.01" />')
    comment = text.replace('<body name="body_400"', '<!-- bench 400: <body> --><body name="body_400"')
    named = text.replace('"body_500_look"', '"龙身_500"')
    return [moved, classes, comment, named]


def test_a_long_file_in_chunks_is_the_parsers_model(long_text):
    assert BENCHES + 1 >= MIN_BODIES
    for text in [long_text, *_edits(long_text), model_text(DragonDesign(benches=BENCHES, body_length_m=2.0,
                                                                         width_m=0.25, hole_offset_m=0.2))]:
        spec = spec_from_xml(text.encode())
        assert spec is not None
        assert _mjb(spec.compile()) == _mjb(mujoco.MjModel.from_xml_string(text))


def test_load_model_parses_a_long_file_in_chunks(tmp_path, long_text, monkeypatch):
    path = tmp_path / "long.xml"
    path.write_text(long_text)
    specs = []
    monkeypatch.setattr("dragon_mj.model.loading.spec_from_xml", lambda data: specs.append(spec_from_xml(data)) or specs[-1])
    chunked = load_model(path)
    assert len(specs) == 1 and specs[0] is not None
    assert _mjb(chunked) == _mjb(mujoco.MjModel.from_xml_path(str(path))) == _mjb(model_from_text(long_text))


@pytest.mark.parametrize("edit", [
    ("<worldbody>", '<worldbody><geom name="floor" type="plane" size="9 9 1" />'),  # a world that is not bodies only
    ("<default>", '<asset><texture name="t" builtin="checker" width="8" height="8" /></asset><default>'),
    ('<site name="body_200_front" class="segment_front" />',
     '<site name="body_200_front" class="segment_front" /><frame><geom size="0.1" /></frame>'),
])
def test_files_of_another_shape_are_parsed_whole(long_text, edit):
    text = long_text.replace(*edit, 1)
    assert spec_from_xml(text.encode()) is None
    mujoco.MjModel.from_xml_string(text)  # still a model, parsed whole


def test_short_and_malformed_files_are_parsed_whole(long_text):
    assert spec_from_xml(model_text(DragonDesign()).encode()) is None
    assert spec_from_xml(long_text[:-40].encode()) is None


def test_mujocos_message_names_a_problem_of_a_long_file(tmp_path, long_text):
    path = tmp_path / "long.xml"
    path.write_text(long_text.replace('class="segment_look" pos="0 0 0.55"', 'class="no_such_class"', 1))
    with pytest.raises(ModelError, match="no_such_class") as err:
        load_model(path)
    assert "line" in str(err.value)
