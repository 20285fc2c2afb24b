"""Parsing a long MJCF file in chunks: the spec MuJoCo's parser makes, in about linear time.

MuJoCo 4.0.1's XML parser grows as the square of the elements (each addition rebuilds the lists of the
kinematic tree, :mod:`dragon_mj.model.copies`). :func:`spec_from_xml` parses the file without the bodies
of its world (the skeleton), then those bodies a chunk at a time, and attaches the chunks to the skeleton
in the file's order: 0.3 s for the 2,000-bench dragon instead of 1.6 s, to the parser's model byte for
byte (tests/test_loading.py). Only a file of a plain shape (:data:`SECTIONS`, :data:`BODY_TAGS`, at least
:data:`MIN_BODIES` bodies) is parsed so; for any other, and for one MuJoCo rejects, it returns None and
the caller parses the file whole, so that MuJoCo's own message names the problem. How: docs/model.md.
"""

from __future__ import annotations

import math
import xml.parsers.expat

import mujoco

SECTIONS = frozenset({"compiler", "option", "size", "visual", "statistic", "default", "worldbody", "contact",
                      "equality"})
BODY_TAGS = frozenset({"body", "joint", "freejoint", "geom", "site", "inertial", "camera", "light"})
# Fewest bodies in the world for parsing in chunks: below, MuJoCo's parser is as fast (measured: 500 to 600).
MIN_BODIES = 600


class _NotPlain(Exception):
    """The file is not of the shape parsed in chunks."""


def spec_from_xml(data: bytes) -> mujoco.MjSpec | None:
    """The spec of the MJCF text ``data``, parsed in chunks; None when the file is not of the plain shape
    or MuJoCo rejects a part (parse it whole then)."""
    try:
        sections, bodies, world_end = _layout(data)
    except (_NotPlain, xml.parsers.expat.ExpatError):
        return None
    if len(bodies) < MIN_BODIES:
        return None
    # The offsets count bytes: the chunks are cut from the bytes, then decoded.
    header = b"<mujoco>" + sections.get("compiler", b"") + sections.get("default", b"")
    try:
        spec = mujoco.MjSpec.from_string((data[:bodies[0]] + data[world_end:]).decode("utf-8"))
        named = _unname([*spec.equalities, *spec.excludes])
        ends = bodies[1:] + [world_end]
        size = math.isqrt(len(bodies))
        for first in range(0, len(bodies), size):
            last = min(first + size, len(bodies)) - 1
            chunk = mujoco.MjSpec.from_string(
                (header + b"<worldbody>" + data[bodies[first]:ends[last]] + b"</worldbody></mujoco>").decode("utf-8"))
            named += _attach(spec, chunk, f"~chunk{first}~")
    except ValueError:  # MuJoCo's errors, and text that is not UTF-8
        return None
    for element, name in named:
        element.name = name
    return spec


def _layout(data: bytes) -> tuple[dict[str, bytes], list[int], int]:
    """The top-level sections' text by tag, the byte offset of each body of the world, and of ``</worldbody>``.

    Raises:
      _NotPlain: when the file is not of the plain shape (see the module's docstring).
      xml.parsers.expat.ExpatError: when it is not well-formed XML.
    """
    parser = xml.parsers.expat.ParserCreate()
    path: list[str] = []
    starts: list[tuple[str, int]] = []  # top-level sections and where they start
    bodies: list[int] = []
    ends: dict[str, int] = {}

    def start(tag, attributes):
        depth = len(path)
        if depth == 0 and tag != "mujoco":
            raise _NotPlain
        if depth == 1:
            if tag not in SECTIONS or any(tag == seen for seen, _ in starts):
                raise _NotPlain
            starts.append((tag, parser.CurrentByteIndex))
        elif depth >= 2 and path[1] == "worldbody":
            if tag not in BODY_TAGS or (depth == 2 and tag != "body"):
                raise _NotPlain
            if depth == 2:
                bodies.append(parser.CurrentByteIndex)
        path.append(tag)

    def end(tag):
        path.pop()
        if len(path) == 1 and tag == "worldbody":
            ends["world"] = parser.CurrentByteIndex
        elif not path:
            ends["root"] = parser.CurrentByteIndex

    parser.StartElementHandler, parser.EndElementHandler = start, end
    parser.Parse(data, True)
    if "world" not in ends or not bodies:
        raise _NotPlain
    offsets = [at for _, at in starts] + [ends["root"]]
    sections = {tag: data[at:following] for (tag, at), following in zip(starts, offsets[1:])}
    return sections, bodies, ends["world"]


def _unname(elements) -> list[tuple[object, str]]:
    """Take the names off ``elements``; returns the named ones with their names."""
    named = [(element, element.name) for element in elements if element.name]
    for element, _ in named:
        element.name = ""
    return named


def _attach(spec: mujoco.MjSpec, chunk: mujoco.MjSpec, prefix: str) -> list[tuple[object, str]]:
    """Attach ``chunk``'s world to ``spec``'s, by reference and unnamed, its elements keeping their classes
    (``spec``'s of the same names); returns the named elements with their names."""
    chunk.copy_during_attach = False
    elements = [element for body in chunk.bodies[1:]
                for element in (body, *body.joints, *body.geoms, *body.sites, *body.cameras, *body.lights)]
    named = _unname(elements)
    spec.attach(chunk, prefix=prefix, frame=spec.worldbody.add_frame())
    classes: dict[str, mujoco.MjsDefault] = {}
    for element in elements:
        cls = element.classname.name
        if cls not in classes:
            classes[cls] = spec.find_default(cls.removeprefix(prefix))
        element.classname = classes[cls]
    spec.delete(spec.find_default(prefix + "main"))
    return named
