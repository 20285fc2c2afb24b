"""A certificate in the spiral's own coordinates: which bench pairs cannot come near each other.

Each board's ranges of rho, Theta (the unwrapped polar angle) and eta = rho - b Theta, at moments and
swept over intervals of the motion (:func:`spiral_boxes`): two boards are at least delta apart when their
radial ranges are, or when for every winding difference m their eta ranges are g delta apart or their
Theta ranges delta / rho0 apart. Derivation: ``docs/proofs/spiral.md``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dragon_mj.kinematics.benches import board_frame
from dragon_mj.proofs.bounds import bench_extents, board_twists

# Boards whose outline comes nearer the centre than this (m), or whose eta range spans half a pitch
# or more, get no spiral coordinates: only their radial range separates them.
RHO_FLOOR_M = 1.0
# Samples along each long edge of a board (the eta range between them is bounded).
EDGE_SEGMENTS = 6
# Relative allowance for the change of the rate bounds within one interval (as the clearance scan's).
RATE_ALLOWANCE = 0.1


@dataclasses.dataclass(frozen=True)
class SpiralBoxes:
    """Each board's ranges of spiral coordinates at T moments, all shape (K, T).

    Attributes:
      theta_lo, theta_hi: unwrapped polar angle range (rad); the winding makes the centre's eta lie in
        [-p/4, 3p/4).
      eta_lo, eta_hi: range of rho - b Theta (m).
      rho_lo, rho_hi: radial range (m).
      tame: whether the spiral coordinates apply (rho_lo >= RHO_FLOOR_M and the eta range under p/2).
      omega: the board's angular velocity (rad/s).
      centre_speed: |c|, the speed the spiral centre would have moving with the board (m/s).
      point_speed: the largest speed of any of the board's points (m/s).
      eta_drift, eta_spread: every point's eta changes at a rate within eta_drift +- eta_spread (m/s).
    """

    theta_lo: np.ndarray
    theta_hi: np.ndarray
    eta_lo: np.ndarray
    eta_hi: np.ndarray
    rho_lo: np.ndarray
    rho_hi: np.ndarray
    tame: np.ndarray
    omega: np.ndarray
    centre_speed: np.ndarray
    point_speed: np.ndarray
    eta_drift: np.ndarray
    eta_spread: np.ndarray


def _outline(geometry, xy_m: np.ndarray):
    """Points along each board's outline: two long edges of EDGE_SEGMENTS+1 points, shape (K, T, P) x, y;
    and the longest gap between two points along an edge (m), shape (K, 1)."""
    k = xy_m.shape[0] - 1
    front, rear = xy_m[:-1], xy_m[1:]
    unit, length = board_frame(front, rear)
    ux, uy = unit[..., 0], unit[..., 1]
    fr = geometry.front_reach_m[:k, None, None]
    rr = geometry.rear_reach_m[:k, None, None]
    hw = geometry.half_width_m[:k, None, None]
    lam = np.linspace(0.0, 1.0, EDGE_SEGMENTS + 1)
    along = -rr + (length[..., None] + fr + rr) * lam
    bx = rear[..., 0, None] + along * ux[..., None]
    by = rear[..., 1, None] + along * uy[..., None]
    nx, ny = -hw * uy[..., None], hw * ux[..., None]
    x = np.concatenate((bx + nx, bx - nx), axis=-1)
    y = np.concatenate((by + ny, by - ny), axis=-1)
    gap = np.maximum((geometry.handle_distance_m[:k] + geometry.front_reach_m[:k] + geometry.rear_reach_m[:k])
                     / EDGE_SEGMENTS, 2.0 * geometry.half_width_m[:k])
    return x, y, gap[:, None]


def spiral_boxes(geometry, xy_m: np.ndarray, velocity_mps: np.ndarray, pitch_m: float) -> SpiralBoxes:
    """The boards' spiral-coordinate ranges and their rate bounds.

    Args:
      geometry: the dragon's geometry.
      xy_m: handle centres (m), shape (K+1, T, 2).
      velocity_mps: handle velocities (m/s), shape (K+1, T, 2).
      pitch_m: the spirals' pitch p (m).
    """
    b = pitch_m / (2.0 * np.pi)
    x, y, gap = _outline(geometry, xy_m)
    rho_lo, rho_hi = bench_extents(geometry, xy_m)
    # Unwrap each board's angles about its first outline point, then pick the winding of its middle.
    phi = np.arctan2(y, x)
    ref = phi[..., :1]
    phi = ref + np.remainder(phi - ref + np.pi, 2.0 * np.pi) - np.pi
    rho = np.hypot(x, y)
    eta = rho - b * phi
    mid = 0.5 * (eta.min(axis=-1) + eta.max(axis=-1))
    winding = np.floor((mid + 0.25 * pitch_m) / pitch_m)
    theta_lo = phi.min(axis=-1) + 2.0 * np.pi * winding
    theta_hi = phi.max(axis=-1) + 2.0 * np.pi * winding
    safe_rho = np.maximum(rho_lo, 1e-9)
    bulge = (1.0 / safe_rho + 2.0 * b / safe_rho ** 2) * gap ** 2 / 8.0
    eta_lo = eta.min(axis=-1) - winding * pitch_m - bulge
    eta_hi = eta.max(axis=-1) - winding * pitch_m + bulge
    tame = (rho_lo >= RHO_FLOOR_M) & (eta_hi - eta_lo < 0.5 * pitch_m)
    # Rates from the front handle's velocity and the bench's angular velocity.
    omega, vmax = board_twists(geometry, xy_m, velocity_mps)
    front, vf = xy_m[:-1], velocity_mps[:-1]
    cx = vf[..., 0] + omega * front[..., 1]
    cy = vf[..., 1] - omega * front[..., 0]
    c = np.hypot(cx, cy)
    # eta's rate at a point P: -b omega + c.w(P), w = P^ - (b / rho) P^perp; from the centre C of the
    # board, |w(P) - w(C)| <= g |phi - phi_C| + b |rho - rho_C| / rho_lo^2 (rho, phi between C's and P's).
    xc, yc = x.mean(axis=-1), y.mean(axis=-1)
    rho_c = np.hypot(xc, yc)
    phi_c = ref[..., 0] + np.remainder(np.arctan2(yc, xc) - ref[..., 0] + np.pi, 2.0 * np.pi) - np.pi
    ux, uy = np.cos(phi_c), np.sin(phi_c)
    k_c = b / np.maximum(rho_c, 1e-9)
    drift = -b * omega + cx * (ux + k_c * uy) + cy * (uy - k_c * ux)
    spread_phi = np.maximum(phi.max(axis=-1) - phi_c, phi_c - phi.min(axis=-1))
    spread_rho = np.maximum(rho_hi - rho_c, rho_c - rho_lo)
    g = np.sqrt(1.0 + (b / safe_rho) ** 2)
    spread = c * (g * spread_phi + b * spread_rho / safe_rho ** 2)
    return SpiralBoxes(theta_lo, theta_hi, eta_lo, eta_hi, rho_lo, rho_hi, tame, omega, c, vmax, drift, spread)


def spiral_pitch(motion) -> float:
    """The pitch (m) of the spirals ``motion`` walks: the turn-around's, or the coil-in's."""
    turn = getattr(motion, "turn", None)
    return float(turn.pitch_m if turn is not None else motion.path.pitch_m)


def coil_in_end_u(path) -> float:
    """The path parameter where the coil-in spiral ends: the turn's entry, or none (the coil-in alone)."""
    joints = getattr(path, "joint_u", None)
    return float(joints[0]) if joints is not None else np.inf


def coil_out_start_u(path) -> float:
    """The path parameter where the coil-out spiral starts: the turn's exit, or none (the coil-in alone)."""
    joints = getattr(path, "joint_u", None)
    return float(joints[-1]) if joints is not None else np.inf
