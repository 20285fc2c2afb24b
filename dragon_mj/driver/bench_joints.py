"""How each bench of a dragon model moves: three planar joints (as generated) or, in models of earlier
versions, a free joint."""

from __future__ import annotations

import mujoco
import numpy as np

from dragon_mj.model.readback import ModelError

PLANAR_AXES = ((mujoco.mjtJoint.mjJNT_SLIDE, (1, 0, 0)), (mujoco.mjtJoint.mjJNT_SLIDE, (0, 1, 0)),
               (mujoco.mjtJoint.mjJNT_HINGE, (0, 0, 1)))
_PLANAR_TYPES = np.array([jtype for jtype, _ in PLANAR_AXES])
_PLANAR_AXIS = np.array([axis for _, axis in PLANAR_AXES], dtype=float)


def bench_joints(model: mujoco.MjModel, names: tuple[str, ...], body_ids: np.ndarray) -> tuple[bool, np.ndarray,
                                                                                              np.ndarray]:
    """How every bench moves: (free, first qpos address of each bench, first dof address of each bench).

    ``free`` is False when every bench is planar (see :func:`joints_of`), True when every bench has a free joint.

    Raises:
      ModelError: naming the first bench that is neither, or when the benches do not all move alike.
    """
    first, count = model.body_jntadr[body_ids], model.body_jntnum[body_ids]
    if np.all(count == 3):  # all planar, checked for all benches at once
        j = first[:, None] + np.arange(3)
        qpos = model.jnt_qposadr[j]
        if (np.all(model.body_parentid[body_ids] == 0) and np.all(model.body_quat[body_ids] == [1.0, 0.0, 0.0, 0.0])
                and np.all(model.jnt_type[j] == _PLANAR_TYPES) and np.all(model.jnt_axis[j] == _PLANAR_AXIS)
                and not np.any(model.jnt_pos[j]) and np.all(model.qpos0[qpos] == 0)
                and np.all(qpos == qpos[:, :1] + np.arange(3))):
            return False, qpos[:, 0].copy(), model.jnt_dofadr[first].copy()
    joints = [joints_of(model, name) for name in names]
    kinds = {kind for kind, _, _ in joints}
    if len(kinds) != 1:
        raise ModelError("every bench needs the same joints: all planar (slide x, slide y, hinge z) or all free")
    return kinds == {"free"}, np.array([q for _, q, _ in joints]), np.array([v for _, _, v in joints])


def joints_of(model: mujoco.MjModel, name: str) -> tuple[str, int, int]:
    """How bench ``name`` moves: ("planar" or "free", first qpos address, first dof address).

    Raises:
      ModelError: unless its joints are one free joint, or slide x, slide y, hinge z in this order,
        at the body origin, of a body in the world with no rotation of its own.
    """
    body = model.body(name)
    first, count = int(body.jntadr[0]), int(body.jntnum[0])
    if count == 1 and model.jnt_type[first] == mujoco.mjtJoint.mjJNT_FREE:
        return "free", int(model.jnt_qposadr[first]), int(model.jnt_dofadr[first])
    planar = count == 3 and model.body_parentid[body.id] == 0 and np.array_equal(model.body_quat[body.id],
                                                                                 [1, 0, 0, 0])
    if planar:
        for k, (jtype, axis) in enumerate(PLANAR_AXES):
            j = first + k
            planar = planar and (model.jnt_type[j] == jtype and np.array_equal(model.jnt_axis[j], axis)
                                 and not np.any(model.jnt_pos[j]) and model.qpos0[model.jnt_qposadr[j]] == 0
                                 and model.jnt_qposadr[j] == model.jnt_qposadr[first] + k)
    if not planar:
        raise ModelError(f"bench {name}: needs a free joint, or three planar joints (slide along x, slide along y, "
                         "hinge about z, in this order, at the body origin, no ref) in a body of the world")
    return "planar", int(model.jnt_qposadr[first]), int(model.jnt_dofadr[first])
