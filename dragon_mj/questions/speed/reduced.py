"""Question 5's reduced proof: the peak from the first few handles over the first few metres, the rest bounded.

Where benches 1 .. N-1 have one handle distance and the path is a coil-in spiral, the S-curve and a coil-out
spiral, :func:`prove_reduced` proves the whole window's peak from the handles around the turn, by the three facts
of docs/questions/speed.md ("A long dragon"); :func:`reduced_plan` says, from the geometry alone, where they apply.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.kinematics.nearest import CONE_LIMIT_RAD
from dragon_mj.kinematics.turn import TurnMotion
from dragon_mj.kinematics.turn_window import arc_bound_m, entry_curvature
from dragon_mj.proofs.peak_proof import PeakProofError, Samples, WalksBackwardError, first_backward, prove_peak
from dragon_mj.questions.speed.search import (SCAN_STEP_FRACTION, SpeedLimitError, UnitChain, maximise,
                                              search)


@dataclasses.dataclass(frozen=True)
class _Plan:
    """Where the reduced proof of the module applies: the parts it needs, from the geometry alone.

    Attributes:
      samples: coarse samples up to and with s_e (the head's rear handle past the exit there).
      handles: H + 1, the handles scanned up to s_e (handle H on the coil-in there).
      log_ahead: ln B, the bound of ln R_i for the handles on the coil-out (fact 2).
      stretch_m: (exit, exit + L): where the last handle past the exit can be (m of arc length).
      body_handles: M + 1, the body chain's handles behind a handle on that stretch (handle M on the coil-in).
    """

    samples: int
    handles: int
    log_ahead: float
    stretch_m: tuple[float, float]
    body_handles: int


def _first_handle_behind(d: np.ndarray, s_m: float) -> int:
    """The first handle sure to be behind arc length 0 when the head is at ``s_m``: a bench's arc is at least
    its chord, so handle i is at most s_m - (d_0 + ... + d_(i-1)) (m)."""
    return int(np.searchsorted(np.cumsum(d), s_m, side="left")) + 1


def reduced_plan(motion: TurnMotion, s: np.ndarray) -> _Plan | None:
    """The :class:`_Plan` of the reduced proof, or None where one of its conditions fails."""
    path, d = motion.path, np.asarray(motion.geometry.handle_distance_m, dtype=float)
    if d.size < 3 or not np.all(d[1:] == d[1]) or len(path.pieces) < 2:
        return None
    # Only the handle distances matter for the speeds: benches 1 .. N-1 alike in them is what fact 3 needs.
    slope = [piece.polar_form() for piece in (path.pieces[0], path.pieces[-1])]
    if slope[0] is None or slope[1] is None or not (slope[0][3] < 0 < slope[1][3]):
        return None                                  # not a spiral in, then a spiral out
    exit_u = float(path.joint_u[-1])
    k_in = entry_curvature(path)
    k_out = float(np.max(np.abs(path.curvature_bounds(np.array([exit_u]), np.array([exit_u + 1.0]))[:2])))
    inside = arc_bound_m(d[1:2], k_in)                  # a body bench on the coil-in (fact 1)
    outside = arc_bound_m(d[:2], k_out)                 # the head bench and a body bench on the coil-out (fact 2)
    head = arc_bound_m(d[:1], path.max_curvature_per_m())
    if inside is None or outside is None or head is None:
        return None
    if k_in * inside[0] >= CONE_LIMIT_RAD or np.any(k_out * outside >= CONE_LIMIT_RAD):
        return None
    exit_s = float(path.joint_s[-1])
    samples = int(np.searchsorted(s, exit_s + head[0], side="left")) + 1
    if samples >= s.size:
        return None                                  # the window ends about when the head bench leaves the turn
    handles = _first_handle_behind(d, float(s[samples - 1])) + 1
    stretch = (exit_s, exit_s + float(outside[1]))
    body_handles = _first_handle_behind(np.full(d.size, d[1]), stretch[1]) + 1
    if handles > d.size or body_handles > d.size:
        return None                                  # a short dragon: scanned whole
    # Fact 2: the head bench's term and the body benches' telescoped sum; the rate bound on [exit, exit + 1]
    # holds on the whole coil-out (it falls with rho past its peak, see CompositePath.curvature_bounds).
    rate = float(path.curvature_bounds(np.array([exit_u]), np.array([exit_u + 1.0]))[2][0])
    a_head, a_body = outside ** 2 / (6.0 * np.cos(k_out * outside))
    drop_head, drop_body = rate * outside
    log_ahead = float(a_head * k_out * drop_head + a_body * (k_out ** 2 + drop_body * k_out) / 2.0)
    return _Plan(samples, handles, log_ahead, stretch, body_handles)


def prove_reduced(motion: TurnMotion, s: np.ndarray, block: int | None):
    """The module's reduced proof: (the candidates' handles, the :class:`~.peak_proof.PeakProof`), or None
    where it does not apply and the whole window must be scanned.

    Raises:
      SpeedLimitError: where a handle walks backward on the samples up to s_e (the full scan would refuse the
        turn for it too).
    """
    plan = reduced_plan(motion, s)
    if plan is None:
        return None
    path, d = motion.path, motion.geometry.handle_distance_m
    early = UnitChain(path, d[:plan.handles - 1])
    try:
        handle, proof, last_u = search(early, s[:plan.samples], block)
    except WalksBackwardError as err:
        raise SpeedLimitError(f"the peak speed ratio could not be proved: {err}") from err
    except PeakProofError:
        return None
    if not (last_u[1] >= path.joint_u[-1] and last_u[-1] <= path.joint_u[0]):
        return None                                  # the bounds' positions not confirmed by the chain
    if not _body_stays_below(path, d, plan, proof.peak_ratio / math.exp(plan.log_ahead + 1e-12)):
        return None
    return handle, proof


def _body_stays_below(path, d: np.ndarray, plan: _Plan, allowed: float) -> bool:
    """Whether the body chain behind a handle anywhere on the plan's stretch is proved to keep every ratio to
    that handle at most ``allowed`` (times 1 + ``TOL_REL``), its handles behind the last one no faster (fact 1)."""
    if not allowed >= 1.0:
        return False                                 # the handle itself has ratio 1
    body = UnitChain(path, np.full(plan.body_handles - 1, d[1]))
    a, b = plan.stretch_m
    step = float(np.min(d)) * SCAN_STEP_FRACTION
    y = np.linspace(a, b, int(math.ceil((b - a) / step)) + 1)
    state = body.states(y)
    samples = Samples(y, state.u, state.speed_mps)
    if samples.u[-1, -1] > path.joint_u[0] or first_backward(samples) is not None:
        return False
    try:
        proof = prove_peak(path, body.distances_m, samples, allowed, a, 0,
                           lambda h, lo, hi: maximise(body, h, lo, hi))
    except PeakProofError:
        return False
    return proof.peak_ratio <= allowed
