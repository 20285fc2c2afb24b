"""Adding many bodies to an ``MjSpec`` without the cost growing as their square.

MuJoCo 4.0.1 rebuilds its lists of the whole kinematic tree each time an
element is added to a spec (``mjs_addBody``, ``mjs_addGeom``, ..., and so its
XML parser), so a spec of E elements costs O(E^2) to build: 4.6 s for the
2,000-bench dragon, and 80% of parsing its XML. Attaching one spec to another
walks the tree once (and rebuilds the maps of names: the elements are named
after). :func:`add_bodies` adds the bodies to small specs, a block at a time,
and attaches each block by reference (its elements move, so the handles to
them stay valid): O(E sqrt(E)) with blocks of sqrt(count) bodies, about
linear in practice (0.05 s for 2,000 bodies of 3 elements, 0.15 s for 5,000;
the 2,000-bench dragon 0.27 s instead of 4.6 s).
"""

from __future__ import annotations

import functools
import math
import threading
from typing import Callable, Hashable

import mujoco

# Most bodies added straight to the spec, and fewest in a block: below these the attachments cost
# more than the adds they save (measured: the dragon's crossover is near 200 benches, the probe's 300).
MAX_DIRECT = 128
MIN_BLOCK = 16


def add_bodies(spec: mujoco.MjSpec, count: int, add: Callable[[mujoco.MjSpec, int], mujoco.MjsBody],
               classes: mujoco.MjSpec | None = None) -> list[mujoco.MjsBody]:
    """Add ``count`` bodies to ``spec``'s world, after those it has, and return them in order.

    Args:
      spec: the spec to add to.
      count: how many bodies.
      add: ``add(block, k)`` adds body k and its elements, unnamed, to the world body of ``block``
        (a small spec holding the default classes of ``classes``), and returns it.
      classes: a spec with no bodies whose default classes ``add`` uses (by name; ``spec`` has the
        same classes); None for the main class only.

    Returns:
      the bodies, as ``spec``'s elements, with the classes ``add`` gave them: name them now.
    """
    if count <= MAX_DIRECT:
        return [add(spec, k) for k in range(count)]
    block = max(MIN_BLOCK, math.isqrt(count))
    out = []
    for first in range(0, count, block):
        part = mujoco.MjSpec() if classes is None else classes.copy()
        part.copy_during_attach = False  # move the elements: the handles stay valid
        bodies = [add(part, k) for k in range(first, min(first + block, count))]
        prefix = f"~block{first}~"
        spec.attach(part, prefix=prefix, frame=spec.worldbody.add_frame())
        _unprefix(spec, bodies, prefix)
        out += bodies
    return out


def _unprefix(spec: mujoco.MjSpec, bodies: list[mujoco.MjsBody], prefix: str) -> None:
    """Give the attached elements their names and classes back, and drop the classes copied with them."""
    found: dict[str, mujoco.MjsDefault] = {}
    for body in bodies:
        for element in (body, *body.joints, *body.geoms, *body.sites):
            if element.name.startswith(prefix):
                element.name = element.name[len(prefix):]
            cls = element.classname.name
            if cls not in found:
                found[cls] = spec.find_default(cls.removeprefix(prefix))
            element.classname = found[cls]
    spec.delete(spec.find_default(prefix + "main"))


def remembered(build: Callable[[Hashable], mujoco.MjSpec], bodies: Callable[[Hashable], int], kept: int = 4,
               largest: int = 1_000) -> Callable[[Hashable], mujoco.MjSpec]:
    """``build``, remembering the last ``kept`` specs it made and handing out copies of them.

    Copying a spec and resizing its elements costs a fraction of building it (the 223-bench dragon:
    4 ms against 18 ms). A spec takes memory (about 25 KiB a bench for the dragon), so keys of more
    than ``largest`` bodies (``bodies(key)``) are built every time. Safe across threads.
    """
    kept_specs = functools.lru_cache(maxsize=kept)(build)
    lock = threading.Lock()

    def copy_of(key: Hashable) -> mujoco.MjSpec:
        if bodies(key) > largest:
            return build(key)
        with lock:
            return kept_specs(key).copy()

    copy_of.__doc__ = build.__doc__
    return copy_of
