"""The coil-in's clearance scan on the front of the dragon only, where a proof covers the rest.

With benches 1 .. N-1 alike (:mod:`dragon_mj.search.strands`), bench pair
(i, j), i >= 1, at time t is pair (1, j - i + 1) when handle 1 was where
handle i is. So over a window [start, end] of the coil-in, every pair is one
of:

* a pair among the first K benches at a moment of the window: scanned, by
  :class:`dragon_mj.search.clearance.CoilScan` on a driver of those K benches;
* a pair of bench 0 or 1 with a bench from K on: farther apart than
  ``keep_m`` (:func:`dragon_mj.search.probe.benches_near_fronts`, which picks K);
* a pair whose front bench is behind where bench 1 is at ``start``: at
  least ``keep_m`` apart, by bench 1's walk
  (:func:`dragon_mj.search.walk.certify_coil_walk`).

So the front scan's first contact is the dragon's, and no pair it leaves out
comes within ``keep_m`` (``KEEP_M`` by default: enough to rule out a contact;
a caller that needs the smallest clearance too takes the front's closest
approach where it is no farther than ``keep_m``). Where a part does not hold,
the whole dragon is scanned.
"""

from __future__ import annotations

from ..chain import ChainError
from ..coil import CoilIn
from ..sim import DragonSim
from .clearance import CoilScan
from .probe import benches_near_fronts
from .strands import alike_behind_head
from .walk import WALK_BENCHES, certify_coil_walk

# The pairs a front scan leaves out stay at least this far apart (m): enough to rule out a contact.
KEEP_M = 1e-3


def coil_scan(sim: DragonSim, coil: CoilIn, start_s: float, end_s: float, keep_m: float = KEEP_M) -> CoilScan:
    """A clearance scan of ``coil`` for the window [start_s, end_s] (s): on its front benches where the module
    docstring's proof holds with ``keep_m`` (m), else on the whole dragon."""
    geometry = sim.geometry
    if not alike_behind_head(geometry) or geometry.benches < WALK_BENCHES + 2:
        return CoilScan(sim, coil)
    try:
        near = benches_near_fronts(coil, start_s, end_s, within_m=keep_m)
    except ChainError:
        return CoilScan(sim, coil)
    if near >= geometry.benches or not certify_coil_walk(geometry, coil, keep_m, start_s).proved:
        return CoilScan(sim, coil)
    front = sim.front(near)
    return CoilScan(front, CoilIn(front.geometry, coil.scenario))

