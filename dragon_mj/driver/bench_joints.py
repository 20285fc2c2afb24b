"""How each bench of a dragon model moves: three planar joints, slide x, slide y, hinge z (as generated).

A bench on a free joint (a model of an earlier version) is refused: regenerate the model.
"""

from __future__ import annotations

import mujoco
import numpy as np

from dragon_mj.model.readback import ModelError

PLANAR_AXES = ((mujoco.mjtJoint.mjJNT_SLIDE, (1, 0, 0)), (mujoco.mjtJoint.mjJNT_SLIDE, (0, 1, 0)),
               (mujoco.mjtJoint.mjJNT_HINGE, (0, 0, 1)))
_PLANAR_TYPES = np.array([jtype for jtype, _ in PLANAR_AXES])
_PLANAR_AXIS = np.array([axis for _, axis in PLANAR_AXES], dtype=float)


def bench_joints(model: mujoco.MjModel, names: tuple[str, ...], body_ids: np.ndarray) -> tuple[np.ndarray,
                                                                                              np.ndarray]:
    """The first qpos address and the first dof address of every bench's three planar joints.

    Raises:
      ModelError: naming the first bench that does not move on them (see :func:`joints_of`).
    """
    first, count = model.body_jntadr[body_ids], model.body_jntnum[body_ids]
    if np.all(count == 3):  # all planar, checked for all benches at once
        j = first[:, None] + np.arange(3)
        qpos = model.jnt_qposadr[j]
        if (np.all(model.body_parentid[body_ids] == 0) and np.all(model.body_quat[body_ids] == [1.0, 0.0, 0.0, 0.0])
                and np.all(model.jnt_type[j] == _PLANAR_TYPES) and np.all(model.jnt_axis[j] == _PLANAR_AXIS)
                and not np.any(model.jnt_pos[j]) and np.all(model.qpos0[qpos] == 0)
                and np.all(qpos == qpos[:, :1] + np.arange(3))):
            return qpos[:, 0].copy(), model.jnt_dofadr[first].copy()
    joints = [joints_of(model, name) for name in names]
    return np.array([q for q, _ in joints]), np.array([v for _, v in joints])


def joints_of(model: mujoco.MjModel, name: str) -> tuple[int, int]:
    """Bench ``name``'s first qpos address and first dof address.

    Raises:
      ModelError: unless its joints are slide x, slide y, hinge z in this order, at the body origin, of a body
        in the world with no rotation of its own; a free joint is refused with its own message.
    """
    body = model.body(name)
    first, count = int(body.jntadr[0]), int(body.jntnum[0])
    if any(model.jnt_type[first + k] == mujoco.mjtJoint.mjJNT_FREE for k in range(count)):
        raise ModelError(f"bench {name} moves on a free joint (a model of an earlier version); benches move on "
                         "slide x, slide y and hinge z: regenerate the model with python -m dragon_mj.model")
    planar = count == 3 and model.body_parentid[body.id] == 0 and np.array_equal(model.body_quat[body.id],
                                                                                 [1, 0, 0, 0])
    if planar:
        for k, (jtype, axis) in enumerate(PLANAR_AXES):
            j = first + k
            planar = planar and (model.jnt_type[j] == jtype and np.array_equal(model.jnt_axis[j], axis)
                                 and not np.any(model.jnt_pos[j]) and model.qpos0[model.jnt_qposadr[j]] == 0
                                 and model.jnt_qposadr[j] == model.jnt_qposadr[first] + k)
    if not planar:
        raise ModelError(f"bench {name}: needs three planar joints (slide along x, slide along y, hinge about z, "
                         "in this order, at the body origin, no ref) in a body of the world")
    return int(model.jnt_qposadr[first]), int(model.jnt_dofadr[first])
