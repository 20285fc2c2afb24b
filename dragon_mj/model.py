"""Generate the bench dragon's MJCF with ``mujoco.MjSpec``.

The generated file is the source of truth for the dragon's geometry: the rest
of the package reads lengths, widths and hole offsets back from the compiled
model (see :mod:`dragon_mj.geometry`). This module is the only place that
knows the problem's default sizes.

Run ``python -m dragon_mj.model --help`` for the command line.
"""

from __future__ import annotations

import dataclasses
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from .cli import OneLineParser
from .files import write_text_atomic

REPO_MODEL_PATH = Path(__file__).resolve().parents[1] / "models" / "bench_dragon.xml"
PACKAGED_MODEL_PATH = Path(__file__).resolve().parent / "data" / "bench_dragon.xml"

# Height of the collision boards (m). Thick on purpose: MuJoCo's box-box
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
      benches: number of benches, head and tail included (at least 2).
      head_length_m: board length of the head bench.
      body_length_m: board length of every body bench.
      tail_length_m: board length of the tail bench.
      width_m: board width of every bench.
      hole_offset_m: distance from a hole centre to the nearest board end.
      hole_diameter_m: diameter of the handle holes (visual only).
    """

    benches: int = 223
    head_length_m: float = 3.41
    body_length_m: float = 2.20
    tail_length_m: float = 2.20
    width_m: float = 0.30
    hole_offset_m: float = 0.275
    hole_diameter_m: float = 0.055

    def validate(self) -> None:
        """Raise ValueError naming the first size that cannot make a dragon."""
        if self.benches < 2:
            raise ValueError(f"a dragon needs at least 2 benches (head and tail), got {self.benches}")
        for name in ("head_length_m", "body_length_m", "tail_length_m", "width_m", "hole_offset_m",
                     "hole_diameter_m"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        for kind in ("head", "body", "tail"):
            length = getattr(self, f"{kind}_length_m")
            if 2 * self.hole_offset_m >= length:
                raise ValueError(
                    f"the {kind} board ({length} m) is too short for two holes {self.hole_offset_m} m "
                    "from its ends")


def bench_names(benches: int) -> list[str]:
    """Body names front to back: ``head``, ``body_001`` ... ``body_{N-2}``, ``tail``."""
    return ["head"] + [f"body_{k:03d}" for k in range(1, benches - 1)] + ["tail"]


def bench_kind(index: int, benches: int) -> str:
    """Default class of bench ``index`` (0-based): ``head``, ``body`` or ``tail``."""
    return "head" if index == 0 else "tail" if index == benches - 1 else "body"


def _add_kind_defaults(spec: mujoco.MjSpec, kind: str, length: float, design: DragonDesign) -> None:
    """Default classes of one kind of bench: board, look, front, rear."""
    half_span = length / 2 - design.hole_offset_m  # board centre to handle centre
    cls = spec.add_default(kind, spec.default)
    board = spec.add_default(f"{kind}_board", cls)
    board.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    board.geom.size = [length / 2, design.width_m / 2, COLLISION_HALF_HEIGHT_M]
    board.geom.group = COLLISION_GROUP
    board.geom.contype = 1
    board.geom.conaffinity = 1
    board.geom.gap = COLLISION_GAP_M
    board.geom.rgba = COLORS["collision"]
    look = spec.add_default(f"{kind}_look", cls)
    look.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    look.geom.size = [length / 2, design.width_m / 2, VISUAL_THICKNESS_M / 2]
    look.geom.group = VISUAL_GROUP
    look.geom.contype = 0
    look.geom.conaffinity = 0
    look.geom.rgba = COLORS[kind]
    for end, sign in (("front", 1.0), ("rear", -1.0)):
        handle = spec.add_default(f"{kind}_{end}", cls)
        handle.site.pos = [sign * half_span, 0.0, 0.0]
        handle.site.size = [design.hole_diameter_m / 2, 0, 0]
        handle.geom.type = mujoco.mjtGeom.mjGEOM_CYLINDER
        handle.geom.pos = [sign * half_span, 0.0, HANDLE_HEIGHT_M]
        handle.geom.size = [design.hole_diameter_m / 2, HANDLE_HEIGHT_M, 0]
        handle.geom.group = VISUAL_GROUP
        handle.geom.contype = 0
        handle.geom.conaffinity = 0
        handle.geom.rgba = COLORS["handle"]


def build_spec(design: DragonDesign = DragonDesign()) -> mujoco.MjSpec:
    """Build the dragon as an ``MjSpec``, laid out straight along -x.

    The head's front handle sits at the origin; each bench's body frame has
    its origin at the board centre and its x axis from rear to front handle.
    """
    design.validate()
    spec = mujoco.MjSpec()
    spec.modelname = "bench_dragon"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = 0.01
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.visual.global_.offwidth = 1920
    spec.visual.global_.offheight = 1080
    spec.visual.quality.shadowsize = 0
    spec.visual.quality.offsamples = 0
    spec.visual.map.znear = 0.01
    spec.stat.extent = 20.0
    spec.stat.center = [0.0, 0.0, 0.0]

    lengths = {"head": design.head_length_m, "body": design.body_length_m, "tail": design.tail_length_m}
    for kind, length in lengths.items():
        _add_kind_defaults(spec, kind, length, design)

    names = bench_names(design.benches)
    x_front = 0.0
    for index, name in enumerate(names):
        kind = bench_kind(index, design.benches)
        half_span = lengths[kind] / 2 - design.hole_offset_m
        body = spec.worldbody.add_body(name=name, pos=[x_front - half_span, 0.0, 0.0])
        body.childclass = kind
        body.add_freejoint(name=f"{name}_free")
        body.add_geom(name=f"{name}_board", default=spec.find_default(f"{kind}_board"))
        body.add_geom(name=f"{name}_look", default=spec.find_default(f"{kind}_look"),
                      pos=[0.0, 0.0, VISUAL_BOARD_Z_M[index % 2]])
        for end in ("front", "rear"):
            cls = spec.find_default(f"{kind}_{end}")
            body.add_site(name=f"{name}_{end}", default=cls)
            body.add_geom(name=f"{name}_{end}_handle", default=cls)
        x_front -= 2 * half_span

    mocap = spec.worldbody.add_body(name="head_mocap", mocap=True, pos=[0.0, 0.0, 0.0])
    mocap.add_site(name="head_mocap_site", size=[design.hole_diameter_m, 0, 0], rgba=[1, 0, 0, 1])
    weld = spec.add_equality(name="head_mocap_weld", type=mujoco.mjtEq.mjEQ_WELD,
                             objtype=mujoco.mjtObj.mjOBJ_SITE)
    weld.name1, weld.name2 = "head_mocap_site", "head_front"

    for front, rear in zip(names[:-1], names[1:]):
        link = spec.add_equality(name=f"{front}_{rear}_link", type=mujoco.mjtEq.mjEQ_CONNECT,
                                 objtype=mujoco.mjtObj.mjOBJ_SITE)
        link.name1, link.name2 = f"{front}_rear", f"{rear}_front"
        spec.add_exclude(name=f"{front}_{rear}_stacked", bodyname1=front, bodyname2=rear)
    return spec


def _class_positions(design: DragonDesign) -> dict[str, dict[str, str]]:
    """The ``pos`` of the site and handle geom of every ``<kind>_<end>`` class, as MJCF text."""
    lengths = {"head": design.head_length_m, "body": design.body_length_m, "tail": design.tail_length_m}
    out = {}
    for kind, length in lengths.items():
        half_span = length / 2 - design.hole_offset_m
        for end, sign in (("front", 1.0), ("rear", -1.0)):
            x = f"{sign * half_span:.12g}"
            out[f"{kind}_{end}"] = {"site": f"{x} 0 0", "geom": f"{x} 0 {HANDLE_HEIGHT_M:.12g}"}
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
            for tag in ("site", "geom"):
                element = default.find(tag)
                if element is not None:
                    element.set("pos", positions[cls][tag])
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


def generate(design: DragonDesign, out: Path) -> Path:
    """Build, compile (to check it) and write the model XML; return the path."""
    spec = build_spec(design)
    expected = spec.compile()
    text = to_xml(spec, design)
    written = mujoco.MjModel.from_xml_string(text)
    if not (np.allclose(written.site_pos, expected.site_pos, atol=1e-12)
            and np.allclose(written.geom_pos, expected.geom_pos, atol=1e-12)
            and np.allclose(written.geom_size, expected.geom_size, atol=1e-12)):
        raise RuntimeError("the written MJCF does not compile to the spec's model")
    write_text_atomic(out, text)
    return out


def _parser() -> OneLineParser:
    d = DragonDesign()
    p = OneLineParser(prog="python -m dragon_mj.model",
                                description="Generate the bench dragon MJCF model with MjSpec.")
    p.add_argument("--out", type=Path, default=REPO_MODEL_PATH, help="output XML (default: %(default)s)")
    p.add_argument("--benches", type=int, default=d.benches, help="benches, head and tail included (%(default)s)")
    p.add_argument("--head-length", type=float, default=d.head_length_m, help="head board length, m (%(default)s)")
    p.add_argument("--body-length", type=float, default=d.body_length_m, help="body board length, m (%(default)s)")
    p.add_argument("--tail-length", type=float, default=d.tail_length_m, help="tail board length, m (%(default)s)")
    p.add_argument("--width", type=float, default=d.width_m, help="board width, m (%(default)s)")
    p.add_argument("--hole-offset", type=float, default=d.hole_offset_m,
                   help="hole centre to nearest board end, m (%(default)s)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    design = DragonDesign(benches=args.benches, head_length_m=args.head_length, body_length_m=args.body_length,
                          tail_length_m=args.tail_length, width_m=args.width, hole_offset_m=args.hole_offset)
    try:
        design.validate()
        if args.out.is_dir():
            raise ValueError(f"--out {args.out} is a directory; give a file name ending in .xml")
        out = generate(design, args.out)
    except (ValueError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {out} ({design.benches} benches)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
