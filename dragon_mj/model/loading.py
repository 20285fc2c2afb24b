"""Loading a dragon MJCF file: every problem with the file is a one-line ModelError that names it.

The file is checked before MuJoCo sees it: it must be a readable, non-empty
regular file, and every number in it finite (a NaN or infinite number is
reported with its element and attribute; MuJoCo would accept some and write
``MUJOCO_LOG.TXT`` into the working folder later). The compiled model's
numbers are checked again by :func:`dragon_mj.model.readback.read_geometry`. A long
file of a plain shape (a festival dragon) is parsed in chunks
(:mod:`dragon_mj.model.chunked_xml`), to the same model.
"""

from __future__ import annotations

import math
import os
import stat
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco

from dragon_mj.model.chunked_xml import spec_from_xml
from dragon_mj.model.readback import ModelError

# Attributes that hold names, file paths or keywords, never numbers.
_WORD_ATTRIBUTES = frozenset({"name", "class", "childclass", "file", "prefix", "model", "content_type", "type",
                              "mode", "material", "mesh", "texture", "hfield", "target", "joint", "body", "site",
                              "geom", "body1", "body2", "geom1", "geom2", "site1", "site2", "joint1", "joint2",
                              "tendon", "actuator", "objname", "objtype", "meshdir", "texturedir", "assetdir",
                              "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback", "builtin"})


def load_model(path: str | Path) -> mujoco.MjModel:
    """Check and compile an MJCF file, turning every problem into a ModelError that names the file."""
    path = Path(path)
    text = _read(path)
    _check_numbers(path, text)
    model = _compile_in_chunks(text)
    if model is not None:
        return model
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as err:
        # MuJoCo's message spans lines ("XML parse error 14:" then the details): keep it on one.
        detail = " ".join(line.strip() for line in str(err).strip().splitlines() if line.strip())
        raise ModelError(f"model {path} cannot be loaded: {detail or 'MuJoCo gave no reason'}; "
                         "check the file is a complete MJCF model") from None


def model_from_text(text: str) -> mujoco.MjModel:
    """Compile MJCF text held in memory (a generated dragon), in chunks when it is long (as :func:`load_model`)."""
    model = _compile_in_chunks(text.encode("utf-8"))
    return mujoco.MjModel.from_xml_string(text) if model is None else model


def _compile_in_chunks(data: bytes) -> mujoco.MjModel | None:
    """The model of a long plain MJCF text, parsed in chunks (:mod:`dragon_mj.model.chunked_xml`: MuJoCo's parser
    grows as the square of the elements); None when it is not such a text, or MuJoCo rejects it (parsed
    whole then, for MuJoCo's own message)."""
    spec = spec_from_xml(data)
    if spec is None:
        return None
    try:
        return spec.compile()
    except ValueError:
        return None


def _read(path: Path) -> bytes:
    """The file's bytes; a ModelError saying what the path is when it is not a readable model file."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise ModelError(f"model file not found: {path}") from None
    except OSError as err:
        raise ModelError(f"model file {path} cannot be read: {err.strerror}") from None
    if stat.S_ISDIR(mode):
        raise ModelError(f"model {path} is a folder; give an MJCF file (e.g. models/bench_dragon.xml)")
    if not stat.S_ISREG(mode):
        raise ModelError(f"model {path} is not a regular file (a device, pipe or socket); give an MJCF file")
    try:
        data = path.read_bytes()
    except PermissionError:
        raise ModelError(f"model file {path} cannot be read: permission denied (check its mode, chmod u+r)") from None
    except OSError as err:
        raise ModelError(f"model file {path} cannot be read: {err.strerror}") from None
    if not data.strip():
        raise ModelError(f"model file {path} is empty")
    return data


# Digits read as 0 and letters in lower case, for :func:`_may_not_be_finite`.
_FOLD = bytes.maketrans(b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ", b"0000000000abcdefghijklmnopqrstuvwxyz")


def _may_not_be_finite(data: bytes) -> bool:
    """False when no number in ``data`` can read as NaN or infinite (ASCII, and no "nan", "inf", exponent of
    three digits or run of 309 digits anywhere); True when one might (:func:`_check_numbers` then looks)."""
    if not data.isascii():
        return True  # float() reads other scripts' digits too
    folded = data.translate(_FOLD)
    return any(word in folded for word in (b"nan", b"inf", b"e000", b"e+000", b"0" * 309))


def _check_numbers(path: Path, data: bytes) -> None:
    """Raise ModelError at the first attribute that is all numbers with one of them NaN or infinite."""
    if not _may_not_be_finite(data):
        return  # 2 ms for the 2,000-bench dragon; reading every attribute takes 0.1 s
    try:
        root = ET.fromstring(data)
    except ET.ParseError:
        return  # MuJoCo's parser reports it, with its line
    stack = [(root, "")]
    while stack:
        element, where = stack.pop()
        name = element.get("name") or element.get("class")
        label = f"<{element.tag} {'name' if element.get('name') else 'class'}=\"{name}\">" if name \
            else f"<{element.tag}>{where}"
        for attribute, value in element.attrib.items():
            if attribute in _WORD_ATTRIBUTES:
                continue
            numbers = _numbers(value)
            if numbers and not all(math.isfinite(v) for v in numbers):
                raise ModelError(f"model {path}: {label} has {attribute}=\"{value.strip()}\"; every number in "
                                 "the model must be finite")
        inside = f" in {label}" if name else where
        stack.extend((child, inside) for child in reversed(list(element)))


def _numbers(value: str) -> list[float] | None:
    """The numbers of an attribute value (``"0 0 1"``), or None when it is not a list of numbers."""
    out = []
    for token in value.split():
        try:
            out.append(float(token))
        except ValueError:
            return None
    return out
