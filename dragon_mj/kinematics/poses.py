"""Planar poses of rigid benches from their handles: pure kinematics, no MuJoCo call.

Each bench's body frame has its origin and x axis fixed in the bench; its two
handle sites are given in that frame (:class:`BenchFrames`, read from the
model). From the handle centres (and velocities) of the first K benches at T
moments, :func:`bench_poses` gives every bench's body-frame origin, rotation
about z, and planar twist.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:                      # only for the annotation: the kinematics runs without MuJoCo
    import mujoco


@dataclasses.dataclass(frozen=True)
class BenchFrames:
    """Where each bench's handles sit in its body frame.

    Attributes:
      front_local_m: the front handle site in the body frame (m), planar part, shape (N, 2).
      axis_angle_rad: angle of the rear-to-front handle axis in the body frame (rad), shape (N,).
    """

    front_local_m: np.ndarray
    axis_angle_rad: np.ndarray

    @classmethod
    def from_model(cls, model: mujoco.MjModel, front_sites: np.ndarray, rear_sites: np.ndarray) -> "BenchFrames":
        """The frames of the benches whose front and rear handle sites are given (site ids, front to back).

        Reads only ``model.site_pos`` (m), a numpy array: no MuJoCo call."""
        front = model.site_pos[front_sites][:, :2].copy()
        axis = front - model.site_pos[rear_sites][:, :2]
        return cls(front, np.arctan2(axis[:, 1], axis[:, 0]))

    @property
    def benches(self) -> int:
        """Number of benches."""
        return len(self.axis_angle_rad)


@dataclasses.dataclass(frozen=True)
class BenchPoses:
    """Planar poses and twists of the first K benches at T moments.

    Attributes:
      origin_m: world position of each bench's body frame origin (m), shape (K, T, 2).
      angle_rad: rotation of each body frame about z (rad), shape (K, T).
      linear_mps: velocity of the body origin (m/s), shape (K, T, 2), or None at rest.
      omega_radps: angular velocity about z (rad/s), shape (K, T), or None at rest.
      head_front_m: the head's front handle (m), where the mocap goes, shape (T, 2).
      planar: the same poses as planar joint coordinates (x m, y m, angle rad), shape (T, K, 3).
      planar_velocity: the twists as planar joint velocities (vx, vy m/s, omega rad/s), shape (T, K, 3),
        or None at rest.
      free_qpos: the same poses as free-joint coordinates (x, y, 0 m, then the unit quaternion
        cos(angle/2), 0, 0, sin(angle/2)), shape (T, K, 7).
    """

    origin_m: np.ndarray
    angle_rad: np.ndarray
    linear_mps: np.ndarray | None
    omega_radps: np.ndarray | None
    head_front_m: np.ndarray
    planar: np.ndarray
    planar_velocity: np.ndarray | None
    free_qpos: np.ndarray

    @property
    def benches(self) -> int:
        """Number of benches posed (a prefix of the dragon, from the head)."""
        return self.angle_rad.shape[0]


def bench_poses(frames: BenchFrames, xy_m: np.ndarray, velocity_mps: np.ndarray | None = None) -> BenchPoses:
    """Poses and twists of the benches carried by the given handles.

    Args:
      frames: the benches' handle sites in their body frames.
      xy_m: handle centres (m), shape (K+1, ..., 2) for the first K benches (K+1 handles).
      velocity_mps: handle velocity vectors (m/s), same shape, or None for rest.

    Returns:
      the bench poses, with the handle axes' trailing shape (...) flattened to T.

    Raises:
      ValueError: when there are not 2 .. N+1 handles.
    """
    xy_m = np.asarray(xy_m, dtype=float)
    xy = xy_m.reshape(xy_m.shape[0], -1, 2)
    k = xy.shape[0] - 1
    if not 1 <= k <= frames.benches:
        raise ValueError(f"need 2 to {frames.benches + 1} handles, got {xy.shape[0]}")
    front, rear = xy[:-1], xy[1:]
    bench = front - rear
    angle = np.arctan2(bench[..., 1], bench[..., 0]) - frames.axis_angle_rad[:k, None]
    c, s = np.cos(angle), np.sin(angle)
    fx, fy = frames.front_local_m[:k, 0, None], frames.front_local_m[:k, 1, None]
    origin = front - np.stack((c * fx - s * fy, s * fx + c * fy), axis=-1)
    planar = np.empty((xy.shape[1], k, 3))
    planar[..., 0] = origin[..., 0].T
    planar[..., 1] = origin[..., 1].T
    planar[..., 2] = angle.T
    free_qpos = np.zeros((xy.shape[1], k, 7))
    free_qpos[..., :2] = planar[..., :2]
    free_qpos[..., 3] = np.cos(angle / 2).T
    free_qpos[..., 6] = np.sin(angle / 2).T
    if velocity_mps is None:
        return BenchPoses(origin, angle, None, None, xy[0], planar, None, free_qpos)
    vel = np.asarray(velocity_mps, dtype=float).reshape(xy.shape)
    vf, vr = vel[:-1], vel[1:]
    length2 = bench[..., 0] ** 2 + bench[..., 1] ** 2
    # Planar rigid motion: omega = ((v_f - v_r) x (f - r)) / |f - r|^2 (z component).
    dv = vf - vr
    omega = (bench[..., 0] * dv[..., 1] - bench[..., 1] * dv[..., 0]) / length2
    arm = origin - front
    lin = vf + omega[..., None] * np.stack((-arm[..., 1], arm[..., 0]), axis=-1)
    planar_velocity = np.empty_like(planar)
    planar_velocity[..., 0] = lin[..., 0].T
    planar_velocity[..., 1] = lin[..., 1].T
    planar_velocity[..., 2] = omega.T
    return BenchPoses(origin, angle, lin, omega, xy[0], planar, planar_velocity, free_qpos)
