"""Question 2: the termination of the coil-in, the first moment two benches touch.

The benches' signed clearance is scanned along the coil-in from t = 0 by
:class:`dragon_mj.search.clearance.CoilScan` (distances from MuJoCo, every
interval between samples proved contact-free by a rate bound), and its first
root is located to ``clearance.ROOT_TOL_S``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..chain import ChainState
from ..coil import CoilIn
from ..scenario import Scenario
from ..sim import DragonSim
from .clearance import CoilScan


class NoTerminationError(RuntimeError):
    """The head reaches the spiral centre before any two benches touch."""


@dataclasses.dataclass(frozen=True)
class Termination:
    """The first contact of the coil-in.

    Attributes:
      time_s: the termination time (s), the first root of the clearance.
      benches: the pair that touches, 1-based (head = 1), front bench first.
      state: every handle's position (m) and speed (m/s) at ``time_s`` (one column).
      whole_samples: samples of the whole dragon the scan took (MuJoCo collision runs).
      pair_samples: moments at which single pairs were evaluated.
    """

    time_s: float
    benches: tuple[int, int]
    state: ChainState
    whole_samples: int = 0
    pair_samples: int = 0

    def summary(self) -> dict:
        """The answer as ``summary.json`` holds it: termination time (s) and the 1-based pair."""
        return {"termination_time_s": self.time_s, "benches": list(self.benches)}


def find_termination(sim: DragonSim, scenario: Scenario) -> Termination:
    """The first moment two non-neighbour benches touch while coiling in.

    Args:
      sim: the MuJoCo driver of the dragon (its boards' gaps are changed).
      scenario: pitch, head speed and start turn of the coil-in.

    Returns:
      the termination time, the pair and the state of every handle then.

    Raises:
      NoTerminationError: when the head would reach the spiral centre first.
      ScenarioError: when a scenario parameter is out of range.
    """
    scenario.validate()
    coil = CoilIn(sim.geometry, scenario)
    end = float(np.nextafter(coil.centre_time_s, 0.0))
    found = CoilScan(sim, coil).scan(0.0, end)
    if found.contact is None:
        raise NoTerminationError(
            f"no two benches touch before the head reaches the spiral centre at {coil.centre_time_s:.6f} s "
            f"(pitch {scenario.pitch_m} m): the coil-in has no termination")
    contact = found.contact
    state = coil.states(np.array([contact.time_s]))
    i, j = contact.benches
    return Termination(contact.time_s, (i + 1, j + 1), state, found.whole_samples, found.pair_samples)
