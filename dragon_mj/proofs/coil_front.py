"""The coil-in's clearance scan on the front of the dragon only, where a proof covers the rest.

With benches 1 .. N-1 alike (:mod:`dragon_mj.proofs.strands`), bench pair
(i, j), i >= 1, at time t is pair (1, j - i + 1) when handle 1 was where
handle i is. So over a window [start, end] of the coil-in, every pair is one
of:

* a pair among the first K benches at a moment of the window: scanned, by
  :class:`dragon_mj.proofs.clearance.CoilScan` on a driver of those K benches;
* a pair of bench 0 or 1 with a bench from K on: farther apart than
  ``keep_m`` (:func:`dragon_mj.proofs.probe.benches_near_fronts`, which picks K);
* a pair whose front bench is behind where bench 1 is at ``start``: at
  least ``keep_m`` apart, by bench 1's walk
  (:func:`dragon_mj.proofs.walk.certify_coil_walk`).

So the front scan's first contact is the dragon's, and no pair it leaves out
comes within ``keep_m`` (``KEEP_M`` by default: enough to rule out a contact;
a caller that needs the smallest clearance too takes the front's closest
approach where it is no farther than ``keep_m``). Where a part does not hold,
the whole dragon is scanned.

A caller that needs only the first contact, or only the window's closest
approach, can ask for the *front pairs* alone (``fronts_only``): pairs (0, j)
and (1, j). A pair (i, j), i >= 2, of the first K benches at a moment of the
window is pair (1, j - i + 1) at the earlier moment handle 1 was where handle
i is: a moment of the window (a front pair there), or one before it (the
walk's). So the front pairs' first contact and closest approach over the
window are the dragon's; their clearance at one moment need not be. Their
rate bound is theirs alone, several times tighter than every pair's, so the
scan takes about a third of the samples.
"""

from __future__ import annotations

from dragon_mj.kinematics.chain import ChainError
from dragon_mj.kinematics.coil import CoilIn
from dragon_mj.driver.sim import DragonSim
from dragon_mj.proofs.clearance import CoilScan
from dragon_mj.proofs.numerics import round_up
from dragon_mj.proofs.front_bounds import benches_near_fronts
from dragon_mj.proofs.strands import alike_behind_head
from dragon_mj.proofs.walk import WALK_BENCHES, certify_coil_walk

# The pairs a front scan leaves out stay at least this far apart (m): enough to rule out a contact.
KEEP_M = 1e-3


# The front pairs: those of the head and bench 1 (0-based) with the benches behind.
FRONTS = 2
# The front benches are taken in multiples of this, so that windows alike share one front driver.
FRONT_STEP = 16


def coil_scan(sim: DragonSim, coil: CoilIn, start_s: float, end_s: float, keep_m: float = KEEP_M,
              fronts_only: bool = False) -> CoilScan:
    """A clearance scan of ``coil`` for the window [start_s, end_s] (s): on its front benches where the module
    docstring's proof holds with ``keep_m`` (m), else on the whole dragon; with ``fronts_only``, of the front
    pairs alone where the proof holds (for the first contact and the window's closest approach only)."""
    geometry = sim.geometry
    if not alike_behind_head(geometry) or geometry.benches < WALK_BENCHES + 2:
        return CoilScan(sim, coil)
    try:
        near = benches_near_fronts(coil, start_s, end_s, within_m=keep_m)
    except ChainError:
        return CoilScan(sim, coil)
    if near >= geometry.benches and not fronts_only:
        return CoilScan(sim, coil)          # every bench is near: the whole dragon, and no walk needed
    if not certify_coil_walk(geometry, coil, keep_m, start_s).proved:
        return CoilScan(sim, coil)
    front = sim.front(min(geometry.benches, round_up(near, FRONT_STEP)))
    motion = coil if front is sim else CoilIn(front.geometry, coil.scenario)
    return CoilScan(front, motion, FRONTS if fronts_only else None)

