"""Generate the bench dragon's MJCF with ``mujoco.MjSpec``.

The generated file is the source of truth for the dragon's geometry: the rest
of the package reads lengths, widths and hole offsets back from the compiled
model (see :mod:`dragon_mj.model.readback`). This module is the only place that
knows the problem's default sizes.

Run ``python -m dragon_mj.model --help`` for the command line.
"""

from __future__ import annotations

import copy as copy_module
import dataclasses
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from dragon_mj.model.copies import add_bodies, remembered

REPO_MODEL_PATH = Path(__file__).resolve().parents[2] / "models" / "bench_dragon.xml"
PACKAGED_MODEL_PATH = Path(__file__).resolve().parents[1] / "data" / "bench_dragon.xml"

# Half height of the collision boards (m). Thick on purpose: MuJoCo's box-box
# depth saturates at the thinner box's thickness along z, so a thick board
# keeps the in-plane signed distance exact for overlaps up to this size.
COLLISION_HALF_HEIGHT_M = 1.0
# Detection gap of the collision boards (m): contacts closer than twice this
# (the gap adds over the two geoms) appear in ``mjData.contact``.
COLLISION_GAP_M = 0.05
VISUAL_THICKNESS_M = 0.04
HANDLE_HEIGHT_M = 0.35
# Visual boards of neighbours alternate between these heights (m) so that the
# stacked ends do not flicker; the collision boards all span the same heights.
VISUAL_BOARD_Z_M = (0.50, 0.55)

COLLISION_GROUP = 3
VISUAL_GROUP = 1

# The most benches the generator makes (head and tail included): loading takes
# about 4 s at 5,000, most of it MuJoCo's compile, which grows as the square of
# the benches (its constants, mj_setConst, over every hinge): 20,000 would take
# over a minute (see README's scaling table).
MAX_BENCHES = 5_000
# MuJoCo's arena per bench (bytes): MuJoCo's default sizing grows as the square
# of the degrees of freedom (1.8 GB at 1,000 free bodies); this holds the
# equality rows and the contacts of a posed dragon with room to spare.
ARENA_KIB_PER_BENCH = 40
ARENA_MIN_MIB = 4

# Default class of each kind of bench. The body benches' classes are "segment_*",
# so no class is named like an MJCF element (``<body childclass="body">``).
KIND_CLASS = {"head": "head", "body": "segment", "tail": "tail"}
# The planar joints of every bench: (name suffix, type, axis). The dance is planar:
# 3 degrees of freedom per bench instead of a free joint's 6.
PLANAR_JOINTS = (("x", mujoco.mjtJoint.mjJNT_SLIDE, (1.0, 0.0, 0.0)),
                 ("y", mujoco.mjtJoint.mjJNT_SLIDE, (0.0, 1.0, 0.0)),
                 ("yaw", mujoco.mjtJoint.mjJNT_HINGE, (0.0, 0.0, 1.0)))
# The command-line flag of each DragonDesign field, for error messages.
FLAGS = {"benches": "--benches", "head_length_m": "--head-length", "body_length_m": "--body-length",
         "tail_length_m": "--tail-length", "width_m": "--width", "hole_offset_m": "--hole-offset",
         "hole_diameter_m": "--hole-diameter"}

COLORS = {
    "head": (0.80, 0.15, 0.10, 1.0),
    "body": (0.90, 0.65, 0.20, 1.0),
    "tail": (0.55, 0.30, 0.15, 1.0),
    "handle": (0.25, 0.18, 0.12, 1.0),
    "collision": (0.2, 0.6, 0.9, 0.3),
}


def default_model_path() -> Path:
    """The default dragon model: the checkout's ``models/`` file, else the packaged copy."""
    if REPO_MODEL_PATH.is_file():
        return REPO_MODEL_PATH
    return PACKAGED_MODEL_PATH


@dataclasses.dataclass(frozen=True)
class DragonDesign:
    """Sizes of a bench dragon, the inputs of the generator (metres).

    Attributes:
      benches: number of benches, head and tail included (2 .. MAX_BENCHES).
      head_length_m: board length of the head bench.
      body_length_m: board length of every body bench.
      tail_length_m: board length of the tail bench; None (the default) takes ``body_length_m``
        (the problem treats the tail as a body bench).
      width_m: board width of every bench.
      hole_offset_m: distance from a hole centre to the nearest board end.
      hole_diameter_m: diameter of the handle holes (visual only).
    """

    benches: int = 223
    head_length_m: float = 3.41
    body_length_m: float = 2.20
    tail_length_m: float | None = None
    width_m: float = 0.30
    hole_offset_m: float = 0.275
    hole_diameter_m: float = 0.055

    def __post_init__(self):
        if self.tail_length_m is None:
            object.__setattr__(self, "tail_length_m", self.body_length_m)

    def validate(self, names: dict[str, str] | None = None) -> None:
        """Raise ValueError naming the first size that cannot make a dragon.

        Args:
          names: how to name each field in the message (default: the field names; the
            command line passes :data:`FLAGS`).
        """
        names = names or {}
        label = lambda field: names.get(field, field)  # noqa: E731
        if not isinstance(self.benches, int) or not 2 <= self.benches <= MAX_BENCHES:
            why = (" (MuJoCo's compile grows as the square of the benches: about 4 s at 5,000, a minute at 20,000)"
                   if isinstance(self.benches, int) and self.benches > MAX_BENCHES else "")
            raise ValueError(f"{label('benches')} must be a whole number from 2 (head and tail) to {MAX_BENCHES}, "
                             f"got {self.benches}{why}")
        for field in ("head_length_m", "body_length_m", "tail_length_m", "width_m", "hole_offset_m",
                      "hole_diameter_m"):
            value = getattr(self, field)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{label(field)} must be a finite positive length in metres, got {value}")
        for kind in ("head", "body", "tail"):
            field = f"{kind}_length_m"
            length = getattr(self, field)
            if 2 * self.hole_offset_m >= length:
                raise ValueError(
                    f"the {kind} board ({label(field)} {length:g} m) is too short for two holes "
                    f"{self.hole_offset_m:g} m ({label('hole_offset_m')}) from its ends")

    def lengths(self) -> dict[str, float]:
        """Board length of each kind of bench (m), by kind: head, body, tail."""
        return {"head": self.head_length_m, "body": self.body_length_m, "tail": self.tail_length_m}


def bench_names(benches: int) -> list[str]:
    """Body names front to back: ``head``, ``body_001`` ... ``body_{N-2}``, ``tail``."""
    return ["head"] + [f"body_{k:03d}" for k in range(1, benches - 1)] + ["tail"]


def bench_kind(index: int, benches: int) -> str:
    """Kind of bench ``index`` (0-based): ``head``, ``body`` or ``tail``."""
    return "head" if index == 0 else "tail" if index == benches - 1 else "body"


def arena_mib(benches: int) -> int:
    """MuJoCo arena (``<size memory>``, MiB) of a dragon of ``benches`` benches."""
    return max(ARENA_MIN_MIB, math.ceil(ARENA_KIB_PER_BENCH * benches / 1024))


def _add_defaults(spec: mujoco.MjSpec) -> None:
    """The shared ``visual`` and ``collision`` classes, and under them one class per kind and part.

    ``collision``: ``<kind>_board`` (the box contacts use); ``visual``: ``<kind>_look`` (the board as
    seen) and ``<kind>_front`` / ``<kind>_rear`` (handle site and cylinder), where kind is
    ``head``, ``segment`` (body benches) or ``tail``. Their sizes and positions are :func:`_size_classes`'s.
    """
    visual = spec.add_default("visual", spec.default)
    visual.geom.group = VISUAL_GROUP
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    collision = spec.add_default("collision", spec.default)
    collision.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    collision.geom.group = COLLISION_GROUP
    collision.geom.contype = 1
    collision.geom.conaffinity = 1
    collision.geom.gap = COLLISION_GAP_M
    collision.geom.rgba = COLORS["collision"]
    for kind, cls in KIND_CLASS.items():
        spec.add_default(f"{cls}_board", collision)
    for kind, cls in KIND_CLASS.items():
        look = spec.add_default(f"{cls}_look", visual)
        look.geom.type = mujoco.mjtGeom.mjGEOM_BOX
        look.geom.rgba = COLORS[kind]
    handle = spec.add_default("handle", visual)
    handle.geom.type = mujoco.mjtGeom.mjGEOM_CYLINDER
    handle.geom.rgba = COLORS["handle"]
    for cls in KIND_CLASS.values():
        for end in ("front", "rear"):
            spec.add_default(f"{cls}_{end}", handle)


def _size_classes(spec: mujoco.MjSpec, design: DragonDesign) -> None:
    """Give the classes of :func:`_add_defaults` the sizes (m) and handle positions of ``design``."""
    handle = spec.find_default("handle")
    handle.site.size = [design.hole_diameter_m / 2, 0, 0]
    handle.geom.size = [design.hole_diameter_m / 2, HANDLE_HEIGHT_M, 0]
    for kind, length in design.lengths().items():
        cls = KIND_CLASS[kind]
        spec.find_default(f"{cls}_board").geom.size = [length / 2, design.width_m / 2, COLLISION_HALF_HEIGHT_M]
        spec.find_default(f"{cls}_look").geom.size = [length / 2, design.width_m / 2, VISUAL_THICKNESS_M / 2]
        half_span = length / 2 - design.hole_offset_m  # board centre to handle centre
        for end, sign in (("front", 1.0), ("rear", -1.0)):
            part = spec.find_default(f"{cls}_{end}")
            part.site.size, part.geom.size = handle.site.size, handle.geom.size
            part.site.pos = [sign * half_span, 0.0, 0.0]
            part.geom.pos = [sign * half_span, 0.0, HANDLE_HEIGHT_M]


def build_spec(design: DragonDesign = DragonDesign()) -> mujoco.MjSpec:
    """Build the dragon as an ``MjSpec``, laid out straight along -x.

    The head's front handle sits at the origin; each bench's body frame has
    its origin at the board centre and its x axis from rear to front handle.
    Each bench moves in the plane: slide joints along x and y and a hinge about z.
    The elements of the last few numbers of benches are remembered and copied
    (:func:`dragon_mj.model.copies.remembered`), then sized (:func:`_size`).
    """
    design.validate()
    spec = _layout_copy(design.benches)
    _size(spec, design)
    return spec


def _layout(benches: int) -> mujoco.MjSpec:
    """A dragon of ``benches`` benches with every element, named and classed, and no sizes yet."""
    spec = mujoco.MjSpec()
    spec.modelname = "bench_dragon"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = 0.01
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.memory = arena_mib(benches) * 2**20
    _add_defaults(spec)
    names = bench_names(benches)

    def add(block: mujoco.MjSpec, index: int) -> mujoco.MjsBody:
        cls = KIND_CLASS[bench_kind(index, benches)]
        body = block.worldbody.add_body()
        for _, jtype, axis in PLANAR_JOINTS:
            body.add_joint(type=jtype, axis=list(axis))
        body.add_geom(default=block.find_default(f"{cls}_board"))
        body.add_geom(default=block.find_default(f"{cls}_look"), pos=[0.0, 0.0, VISUAL_BOARD_Z_M[index % 2]])
        for end in ("front", "rear"):
            default = block.find_default(f"{cls}_{end}")
            body.add_site(default=default)
            body.add_geom(default=default)
        return body

    for name, body in zip(names, add_bodies(spec, benches, add, classes=spec.copy())):
        body.name = name
        for joint, (suffix, _, _) in zip(body.joints, PLANAR_JOINTS):
            joint.name = f"{name}_{suffix}"
        for geom, part in zip(body.geoms, ("board", "look", "front_handle", "rear_handle")):
            geom.name = f"{name}_{part}"
        for site, end in zip(body.sites, ("front", "rear")):
            site.name = f"{name}_{end}"

    mocap = spec.worldbody.add_body(name="head_mocap", mocap=True, pos=[0.0, 0.0, 0.0])
    mocap.add_site(name="head_mocap_site", rgba=[1, 0, 0, 1])
    weld = spec.add_equality(name="head_mocap_weld", type=mujoco.mjtEq.mjEQ_WELD,
                             objtype=mujoco.mjtObj.mjOBJ_SITE)
    weld.name1, weld.name2 = "head_mocap_site", "head_front"

    for front, rear in zip(names[:-1], names[1:]):
        link = spec.add_equality(name=f"{front}_{rear}_link", type=mujoco.mjtEq.mjEQ_CONNECT,
                                 objtype=mujoco.mjtObj.mjOBJ_SITE)
        link.name1, link.name2 = f"{front}_rear", f"{rear}_front"
        spec.add_exclude(name=f"{front}_{rear}_stacked", bodyname1=front, bodyname2=rear)
    return spec


_layout_copy = remembered(_layout, bodies=lambda benches: benches)


def _size(spec: mujoco.MjSpec, design: DragonDesign) -> None:
    """Give a :func:`_layout` of ``design.benches`` benches the sizes and positions of ``design``.

    Every number that depends on the design is set here: the classes', then each element's as its class
    has it (an element copies its class when it is made), and each bench's position.
    """
    _size_classes(spec, design)
    parts = {}
    for cls in KIND_CLASS.values():
        board, look = spec.find_default(f"{cls}_board").geom, spec.find_default(f"{cls}_look").geom
        front, rear = spec.find_default(f"{cls}_front"), spec.find_default(f"{cls}_rear")
        parts[cls] = (board.size, look.size, front.site.pos, front.site.size, front.geom.pos, front.geom.size,
                      rear.site.pos, rear.site.size, rear.geom.pos, rear.geom.size)
    lengths = design.lengths()
    *benches, mocap = spec.worldbody.bodies
    x_front = 0.0  # this bench's front handle (m): the rear handle of the bench ahead
    for index, body in enumerate(benches):
        kind = bench_kind(index, design.benches)
        half_span = lengths[kind] / 2 - design.hole_offset_m
        body.pos = [x_front - half_span, 0.0, 0.0]
        x_front -= 2 * half_span
        board, look, front_handle, rear_handle = body.geoms
        front, rear = body.sites
        (board.size, look.size, front.pos, front.size, front_handle.pos, front_handle.size,
         rear.pos, rear.size, rear_handle.pos, rear_handle.size) = parts[KIND_CLASS[kind]]
    mocap.sites[0].size = [design.hole_diameter_m, 0, 0]


def _class_positions(design: DragonDesign) -> dict[str, dict[str, str]]:
    """The ``pos`` of the site and handle geom of every ``<kind>_<end>`` class, as MJCF text."""
    out = {}
    for kind, length in design.lengths().items():
        half_span = length / 2 - design.hole_offset_m
        for end, sign in (("front", 1.0), ("rear", -1.0)):
            x = f"{sign * half_span:.12g}"
            out[f"{KIND_CLASS[kind]}_{end}"] = {"site": f"{x} 0 0", "geom": f"{x} 0 {HANDLE_HEIGHT_M:.12g}"}
    return out


def to_xml(spec: mujoco.MjSpec, design: DragonDesign) -> str:
    """The spec as MJCF text, with handle positions held by the default classes.

    MuJoCo's XML writer does not write ``pos`` inside ``<default>``; it writes
    it on every element instead. This pass moves the handle positions back
    into the ``<kind>_front`` / ``<kind>_rear`` classes, so that one edit of a
    class moves the handles of every bench of that kind.
    """
    root = ET.fromstring(spec.to_xml())
    positions = _class_positions(design)
    for default in root.iter("default"):
        cls = default.get("class")
        if cls in positions:
            for tag in ("geom", "site"):
                element = default.find(tag)
                if element is None:
                    element = ET.SubElement(default, tag)
                element.set("pos", positions[cls][tag])
    root.find("size").set("memory", f"{arena_mib(design.benches)}M")
    for joint in root.find("worldbody").iter("joint"):
        # The writer leaves out MuJoCo's defaults (a hinge about z); spell them out.
        joint.attrib.setdefault("type", "hinge")
        joint.attrib.setdefault("axis", "0 0 1")
    for tag in ("site", "geom"):
        for element in root.find("worldbody").iter(tag):
            cls = element.get("class")
            if cls in positions and _same_vector(element.get("pos"), positions[cls][tag]):
                del element.attrib["pos"]
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _same_vector(a: str | None, b: str) -> bool:
    if a is None:
        return False
    va, vb = [float(v) for v in a.split()], [float(v) for v in b.split()]
    return len(va) == len(vb) and all(abs(x - y) <= 1e-12 for x, y in zip(va, vb))


# Benches of the small dragon that model_text builds with MjSpec (head, two body benches, tail).
SMALL_BENCHES = 4


def model_text(design: DragonDesign) -> str:
    """The model's MJCF text.

    As dm_control generates only the repetition: MjSpec builds a dragon of
    ``SMALL_BENCHES`` benches (every kind of bench, both visual heights), its
    text is checked to compile to the spec's model, and the body benches are
    then repeated in the XML, in linear time (0.12 s for 2,000 benches, against
    0.9 s for :func:`build_spec` and its XML). The text is what MjSpec writes
    for the whole dragon (tests/test_model.py compares them), except that
    MuJoCo's writer gives 6 significant digits, so from 1,000 m along the
    dragon (bench 605 on) it would round the bodies' positions; the
    repetition writes 12.
    """
    small = dataclasses.replace(design, benches=min(design.benches, SMALL_BENCHES))
    spec = build_spec(small)
    expected = spec.compile()
    text = to_xml(spec, small)
    written = mujoco.MjModel.from_xml_string(text)
    if not (np.allclose(written.site_pos, expected.site_pos, atol=1e-12)
            and np.allclose(written.geom_pos, expected.geom_pos, atol=1e-12)
            and np.allclose(written.geom_size, expected.geom_size, atol=1e-12)):
        raise RuntimeError("the written MJCF does not compile to the spec's model")
    if design.benches == small.benches:
        return text
    return _repeat_benches(text, design)


def _renamed(template: ET.Element, old: str, new: str) -> ET.Element:
    """A copy of ``template`` with every name, body and site reference starting ``old`` starting ``new``."""
    copy = copy_module.deepcopy(template)
    for element in copy.iter():
        for key, value in element.attrib.items():
            if key in ("name", "body1", "body2", "site1", "site2") and value.startswith(old):
                element.set(key, new + value[len(old):])
    return copy


def _repeat_benches(text: str, design: DragonDesign) -> str:
    """The MJCF of a ``SMALL_BENCHES`` dragon, repeated out to ``design.benches`` benches."""
    root = ET.fromstring(text)
    root.find("size").set("memory", f"{arena_mib(design.benches)}M")
    worldbody = root.find("worldbody")
    old = {body.get("name"): body for body in worldbody.findall("body")}
    for body in old.values():
        worldbody.remove(body)
    names = bench_names(design.benches)
    lengths = design.lengths()
    x_front = 0.0
    for index, name in enumerate(names):
        kind = bench_kind(index, design.benches)
        half_span = lengths[kind] / 2 - design.hole_offset_m
        if kind == "body":  # body_001 has the odd visual height, body_002 the even one
            template = "body_001" if index % 2 else "body_002"
            body = _renamed(old[template], template, name)
        else:
            body = old[name]
            for geom in body.iter("geom"):
                if geom.get("name") == f"{name}_look":  # neighbours alternate heights, the tail included
                    geom.set("pos", f"0 0 {VISUAL_BOARD_Z_M[index % 2]:.12g}")
        body.set("pos", f"{x_front - half_span:.12g} 0 0")
        worldbody.append(body)
        x_front -= 2 * half_span
    worldbody.append(old["head_mocap"])
    contact, equality = root.find("contact"), root.find("equality")
    exclude, connect = contact.find("exclude"), equality.find("connect")
    for element in list(contact) + equality.findall("connect"):
        (contact if element.tag == "exclude" else equality).remove(element)
    for front, rear in zip(names[:-1], names[1:]):
        pair = {"name": None, "body1": front, "body2": rear}
        contact.append(ET.Element("exclude", {**exclude.attrib, **pair, "name": f"{front}_{rear}_stacked"}))
        equality.append(ET.Element("connect", {**connect.attrib, "name": f"{front}_{rear}_link",
                                               "site1": f"{front}_rear", "site2": f"{rear}_front"}))
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"
