"""The collision oracle's two models, built from the compiled dragon's boards (see :mod:`dragon_mj.driver.collision`).

Both have one body per bench, in the dragon's order (bench k is body k + 1, its geom is geom k),
named as the bench: the **probe** (the capsule around each board, neighbours excluded, each body on
one slide joint held at 0 and posed through ``body_pos`` and ``body_quat`` by :func:`pose_probe`) and
the **boards** (each board as it is, on a mocap body, for ``mj_geomDistance`` only). Their elements
are added in linear time and those of the last few dragons remembered (:mod:`dragon_mj.model.copies`).
Why the probe is posed so, and what it costs: docs/proofs/oracle.md.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from dragon_mj.model.copies import add_bodies, remembered

# The probe's arena per bench (KiB): room for its contact buffer.
ARENA_KIB_PER_BENCH = 64
ARENA_MIN_MIB = 8


def probe_spec(model: mujoco.MjModel, board_geoms: np.ndarray, names: tuple[str, ...]) -> mujoco.MjSpec:
    """The probe's spec: one capsule per bench, around the board of ``model`` given by ``board_geoms``."""
    spec = _probe_layout(tuple(names))
    rot = np.zeros(9)
    for body, g in zip(spec.worldbody.bodies, board_geoms):
        mujoco.mju_quat2Mat(rot, model.geom_quat[g])
        axis = rot.reshape(3, 3)[:, 0] * model.geom_size[g, 0]
        capsule = body.geoms[0]
        capsule.size = [float(model.geom_size[g, 1]), 0.0, 0.0]
        capsule.fromto = np.concatenate((model.geom_pos[g] - axis, model.geom_pos[g] + axis))
        capsule.margin = float(model.geom_margin[g])
    return spec


def _probe(names: tuple[str, ...]) -> mujoco.MjSpec:
    """The probe's bodies, joints, unsized capsules and exclusions."""
    spec = mujoco.MjSpec()
    spec.modelname = "bench_dragon_probe"
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.memory = max(ARENA_MIN_MIB, math.ceil(ARENA_KIB_PER_BENCH * len(names) / 1024)) * 2**20

    def add(block: mujoco.MjSpec, k: int) -> mujoco.MjsBody:
        body = block.worldbody.add_body(mass=1.0, inertia=[1.0, 1.0, 1.0], explicitinertial=True)
        body.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0.0, 0.0, 1.0])
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE)
        return body

    for body, name in zip(add_bodies(spec, len(names), add), names):
        body.name = name
        body.geoms[0].name = f"{name}_probe"
    for front, rear in zip(names[:-1], names[1:]):
        spec.add_exclude(bodyname1=front, bodyname2=rear)
    return spec


def boards_spec(model: mujoco.MjModel, board_geoms: np.ndarray, names: tuple[str, ...]) -> mujoco.MjSpec:
    """The boards' spec: each board of ``model`` (``board_geoms``) as a box on a mocap body, colliding with nothing.

    Its ``ccd_tolerance`` is the dragon's, at most ``collision.CCD_TOLERANCE`` (set by the caller).
    """
    spec = _boards_layout(tuple(names))
    for body, g in zip(spec.worldbody.bodies, board_geoms):
        box = body.geoms[0]
        box.size, box.pos, box.quat = model.geom_size[g], model.geom_pos[g], model.geom_quat[g]
    return spec


def _boards(names: tuple[str, ...]) -> mujoco.MjSpec:
    """The boards' mocap bodies and unsized boxes."""
    spec = mujoco.MjSpec()
    spec.modelname = "bench_dragon_boards"
    spec.memory = ARENA_MIN_MIB * 2**20

    def add(block: mujoco.MjSpec, k: int) -> mujoco.MjsBody:
        body = block.worldbody.add_body(mocap=True)
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, contype=0, conaffinity=0)
        return body

    for body, name in zip(add_bodies(spec, len(names), add), names):
        body.name = name
        body.geoms[0].name = f"{name}_board"
    return spec


# The layouts of the last few dragons, copied for the next ones (a sweep builds one per configuration).
_probe_layout = remembered(_probe, bodies=len)
_boards_layout = remembered(_boards, bodies=len)


def pose_probe(probe: mujoco.MjModel, free_qpos: np.ndarray) -> None:
    """Pose the first K benches of the probe from free-joint coordinates, shape (K, 7) (``BenchPoses.free_qpos``)."""
    k = len(free_qpos)
    probe.body_pos[1:k + 1] = free_qpos[:, :3]
    probe.body_quat[1:k + 1] = free_qpos[:, 3:]
