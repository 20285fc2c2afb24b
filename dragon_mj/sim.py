"""The MuJoCo driver: puts the dragon where the kinematics says, and reads MuJoCo back.

The dancers carry the handles on the path, so the driver is kinematic: for
each moment it sets the head mocap pose and every bench's free-joint pose
(from its two handles) and velocity (from the handle velocities), then runs
MuJoCo's kinematics. The maths lives in :mod:`dragon_mj.chain`; this module
only sets MuJoCo state and reads MuJoCo results.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from .geometry import DragonGeometry, ModelError, read_geometry


def load_model(path: str | Path) -> mujoco.MjModel:
    """Compile an MJCF file, turning MuJoCo's errors into a ModelError that names the file."""
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"model file not found: {path}")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else "cannot be compiled"
        raise ModelError(f"model {path}: {first}") from None


class DragonSim:
    """A compiled dragon model, its data and the bench geometry read from it.

    Handles are numbered front to back: handle k is bench k's front handle
    and bench k-1's rear handle (bench 0 is the head).

    Args:
      model: the compiled dragon model.
    """

    def __init__(self, model: mujoco.MjModel):
        self.model = model
        self.data = mujoco.MjData(model)
        self.geometry: DragonGeometry = read_geometry(model)
        names = self.geometry.names
        joints = []
        for name in names:
            body = model.body(name)
            jnt = body.jntadr[0] if body.jntnum[0] == 1 else -1
            if jnt < 0 or model.jnt_type[jnt] != mujoco.mjtJoint.mjJNT_FREE:
                raise ModelError(f"bench {name}: needs exactly one free joint")
            joints.append(jnt)
        self._qpos = np.array([model.jnt_qposadr[j] for j in joints])
        self._qvel = np.array([model.jnt_dofadr[j] for j in joints])
        self._front_site = np.array([model.site(f"{n}_front").id for n in names])
        self._rear_site = np.array([model.site(f"{n}_rear").id for n in names])
        # Handle sites in each body's frame (planar part), and each bench's
        # local axis angle (rear -> front).
        self._front_local = model.site_pos[self._front_site][:, :2].copy()
        rear_local = model.site_pos[self._rear_site][:, :2]
        axis = self._front_local - rear_local
        self._axis_angle = np.arctan2(axis[:, 1], axis[:, 0])
        mocap_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "head_mocap")
        self._mocap = int(model.body_mocapid[mocap_body]) if mocap_body >= 0 else -1

    @classmethod
    def from_xml_path(cls, path: str | Path) -> "DragonSim":
        """Load and compile a dragon MJCF file."""
        return cls(load_model(path))

    def set_handles(self, xy_m: np.ndarray, velocity_mps: np.ndarray | None = None) -> None:
        """Pose every bench from its handle positions and run MuJoCo's kinematics.

        Args:
          xy_m: handle centres (m), shape (handles, 2).
          velocity_mps: handle velocity vectors (m/s), shape (handles, 2), or None for rest.
        """
        xy_m = np.asarray(xy_m, dtype=float)
        front, rear = xy_m[:-1], xy_m[1:]
        bench = front - rear
        angle = np.arctan2(bench[:, 1], bench[:, 0]) - self._axis_angle
        c, s = np.cos(angle), np.sin(angle)
        fx, fy = self._front_local[:, 0], self._front_local[:, 1]
        origin = front - np.column_stack((c * fx - s * fy, s * fx + c * fy))
        qpos = self.data.qpos
        qpos[self._qpos] = origin[:, 0]
        qpos[self._qpos + 1] = origin[:, 1]
        qpos[self._qpos + 2] = 0.0
        qpos[self._qpos + 3] = np.cos(angle / 2)
        qpos[self._qpos + 4] = 0.0
        qpos[self._qpos + 5] = 0.0
        qpos[self._qpos + 6] = np.sin(angle / 2)
        if self._mocap >= 0:
            head_angle = angle[0] + self._axis_angle[0]
            self.data.mocap_pos[self._mocap] = (xy_m[0, 0], xy_m[0, 1], 0.0)
            self.data.mocap_quat[self._mocap] = (np.cos(head_angle / 2), 0.0, 0.0, np.sin(head_angle / 2))
        qvel = self.data.qvel
        if velocity_mps is None:
            qvel[:] = 0.0
        else:
            velocity_mps = np.asarray(velocity_mps, dtype=float)
            vf, vr = velocity_mps[:-1], velocity_mps[1:]
            length2 = np.einsum("ij,ij->i", bench, bench)
            # Planar rigid motion: omega = ((v_f - v_r) x (f - r)) / |f - r|^2 (z component).
            dv = vf - vr
            omega = (bench[:, 0] * dv[:, 1] - bench[:, 1] * dv[:, 0]) / length2
            arm = origin - front
            lin = vf + omega[:, None] * np.column_stack((-arm[:, 1], arm[:, 0]))
            qvel[self._qvel] = lin[:, 0]
            qvel[self._qvel + 1] = lin[:, 1]
            qvel[self._qvel + 2] = 0.0
            qvel[self._qvel + 3] = 0.0
            qvel[self._qvel + 4] = 0.0
            qvel[self._qvel + 5] = omega
        mujoco.mj_kinematics(self.model, self.data)

    def handle_positions(self) -> np.ndarray:
        """Handle centres (m) read from MuJoCo's sites, shape (handles, 2).

        Handle 0 is the head's front site; handle k >= 1 is bench k-1's rear site.
        """
        xpos = self.data.site_xpos
        return np.vstack((xpos[self._front_site[:1], :2], xpos[self._rear_site, :2]))
