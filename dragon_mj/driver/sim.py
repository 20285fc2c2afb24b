"""The MuJoCo driver: puts the dragon where the kinematics says, and reads MuJoCo back.

The dancers carry the handles on the path, so the driver is kinematic: for
each moment it sets the head mocap pose and every bench's planar joints (from
its two handles, :mod:`dragon_mj.kinematics.poses`) and velocities, then runs MuJoCo's
kinematics. The maths lives in :mod:`dragon_mj.kinematics.chain`; this module only sets
MuJoCo state and reads MuJoCo results: handle positions and velocities and the
residuals of the equality constraints. Distances between benches come from
the collision oracle (:mod:`dragon_mj.driver.collision`), which the driver poses
alongside the dragon.

Benches are numbered 0 (head) .. N-1 (tail) in this module; the searches
report them 1-based. A bench moves on three planar joints (slide x, slide y,
hinge z, as generated); a model with a free joint is refused
(:mod:`dragon_mj.driver.bench_joints`).
"""

from __future__ import annotations

import copy
import dataclasses
from pathlib import Path

import mujoco
import numpy as np

from dragon_mj.driver.bench_joints import bench_joints
from dragon_mj.driver.links import check_links
from dragon_mj.driver.collision import CCD_TOLERANCE, Clearance, CollisionOracle, Contacts, box_contacts
from dragon_mj.kinematics.benches import DragonGeometry
from dragon_mj.model.readback import ModelError, read_geometry
from dragon_mj.model.loading import load_model
from dragon_mj.kinematics.poses import BenchFrames, BenchPoses, bench_poses

# Front copies (:meth:`DragonSim.front`) each driver keeps for the next calls (each holds an oracle of its own,
# 20 MiB or so: one, which question 3's pitch scans reuse in turn).
FRONT_COPIES = 1

__all__ = ["BenchPoses", "Clearance", "Contacts", "DragonSim", "EqualityResiduals", "load_model"]


class _Prefix:
    """Index the first n entries of a range as a slice (``index[:n]``)."""

    def __init__(self, start: int):
        self.start = start

    def __getitem__(self, part: slice) -> slice:
        return slice(self.start, self.start + part.stop)


def _as_slice_if_contiguous(index: np.ndarray):
    """``index`` itself, or a prefix-slicer over the same entries when they are consecutive."""
    if index.size and np.all(np.diff(index) == 1):
        return _Prefix(int(index[0]))
    return index


@dataclasses.dataclass(frozen=True)
class EqualityResiduals:
    """MuJoCo's constraint residuals (``efc_pos``) of the dragon's equalities.

    Attributes:
      connect_m: for each handle link (connect), site 1 minus site 2 in world coordinates (m), shape (N-1, 3).
      weld: the head mocap weld: 3 position residuals (m) then 3 orientation residuals (rad), shape (6,).
    """

    connect_m: np.ndarray
    weld: np.ndarray

    def max_abs(self) -> float:
        """Largest absolute residual over every equality row."""
        return float(max(np.max(np.abs(self.connect_m), initial=0.0), np.max(np.abs(self.weld), initial=0.0)))


def _ids(model: mujoco.MjModel, obj: mujoco.mjtObj, names, suffix: str) -> np.ndarray:
    """The ids of the elements named ``name + suffix``, one per name (read_geometry checked they exist)."""
    return np.array([mujoco.mj_name2id(model, obj, name + suffix) for name in names])


def _other_collision_margin(model: mujoco.MjModel, bodies: np.ndarray, boards: np.ndarray) -> np.ndarray:
    """Largest margin + gap (m) of each bench body's collision geoms other than its board, 0 without any
    (none in the generated model)."""
    bench_of_body = np.full(model.nbody, -1)
    bench_of_body[bodies] = np.arange(len(bodies))
    bench = bench_of_body[model.geom_bodyid]
    other = (bench >= 0) & ((model.geom_contype != 0) | (model.geom_conaffinity != 0))
    other[boards] = False
    out = np.zeros(len(bodies))
    np.maximum.at(out, bench[other], (model.geom_margin + model.geom_gap)[other])
    return out


class DragonSim:
    """A compiled dragon model, its data, the bench geometry read from it and its collision oracle.

    Handles are numbered front to back: handle k is bench k's front handle
    and bench k-1's rear handle (bench 0 is the head).

    Args:
      model: the compiled dragon model.

    Raises:
      ModelError: when a bench lacks its joints (or moves on a free joint), sites or board.
    """

    def __init__(self, model: mujoco.MjModel):
        self.model = model
        self.data = mujoco.MjData(model)
        self.geometry: DragonGeometry = read_geometry(model)
        names = self.geometry.names
        self._qpos, dofs = bench_joints(model, names, self.geometry.body_ids)
        # Every bench's coordinates and velocities, front to back (a slice when contiguous).
        self._qpos_index = _as_slice_if_contiguous((self._qpos[:, None] + np.arange(3)).ravel())
        self._qvel_index = _as_slice_if_contiguous((dofs[:, None] + np.arange(3)).ravel())
        self._front_site = _ids(model, mujoco.mjtObj.mjOBJ_SITE, names, "_front")
        self._rear_site = _ids(model, mujoco.mjtObj.mjOBJ_SITE, names, "_rear")
        self._handle_sites = np.concatenate((self._front_site[:1], self._rear_site))
        check_links(model, names, self._front_site, self._rear_site)
        self.frames = BenchFrames.from_model(model, self._front_site, self._rear_site)
        # A bench's slide coordinates are its displacement from the body's position in the file.
        self._offset = np.zeros((len(names), 3))
        self._offset[:, :2] = model.body_pos[self.geometry.body_ids, :2]
        mocap_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "head_mocap")
        self._mocap = int(model.body_mocapid[mocap_body]) if mocap_body >= 0 else -1
        self.board_geoms = _ids(model, mujoco.mjtObj.mjOBJ_GEOM, names, "_board")
        self._bench_of_geom = np.full(model.ngeom, -1, dtype=int)
        self._bench_of_geom[self.board_geoms] = np.arange(len(names))
        self._bench_bodies = model.geom_bodyid[self.board_geoms].copy()
        self._other_margin = _other_collision_margin(model, self._bench_bodies, self.board_geoms)
        self._distance_buf = np.zeros(6)
        self._velocity_buf = np.zeros(6)
        # See dragon_mj.driver.collision: mj_geomDistance needs a tight GJK tolerance (pair_distance uses this model).
        model.opt.ccd_tolerance = min(float(model.opt.ccd_tolerance), CCD_TOLERANCE)
        self.oracle = CollisionOracle(model, self.board_geoms, names)
        self._front_copies: dict[int, DragonSim] = {}
        # Every bench's pose as last set, as free-joint coordinates: what the oracle is posed from.
        mujoco.mj_kinematics(model, self.data)
        self._free_qpos = np.zeros((len(names), 7))
        self._free_qpos[:, :2] = self.data.xpos[self.geometry.body_ids, :2]
        self._free_qpos[:, 3:] = self.data.xquat[self.geometry.body_ids]

    def front(self, benches: int) -> "DragonSim":
        """A driver of the first ``benches`` benches only, for searches that need no more.

        It shares this driver's model and data (the benches behind keep whatever pose they had) and
        gets a collision oracle of its own, of those benches; itself when ``benches`` is all of them. The last
        ``FRONT_COPIES`` are kept for the next calls.
        """
        if benches >= self.geometry.benches:
            return self
        if benches in self._front_copies:
            return self._front_copies[benches]
        part = copy.copy(self)
        part.geometry = self.geometry.first(benches)
        part.board_geoms = self.board_geoms[:benches]
        part._bench_bodies = self._bench_bodies[:benches]
        part._other_margin = self._other_margin[:benches]
        part._front_site, part._rear_site = self._front_site[:benches], self._rear_site[:benches]
        part._handle_sites = self._handle_sites[:benches + 1]
        part._free_qpos = self._free_qpos[:benches].copy()
        part._bench_of_geom = np.where(self._bench_of_geom < benches, self._bench_of_geom, -1)
        part.oracle = CollisionOracle(self.model, part.board_geoms, part.geometry.names)
        part._front_copies = {}
        self._front_copies[benches] = part
        while len(self._front_copies) > FRONT_COPIES:
            del self._front_copies[next(iter(self._front_copies))]
        return part

    @classmethod
    def from_xml_path(cls, path: str | Path) -> "DragonSim":
        """Load and compile a dragon MJCF file."""
        return cls(load_model(path))

    # -- posing -----------------------------------------------------------------

    def bench_poses(self, xy_m: np.ndarray, velocity_mps: np.ndarray | None = None) -> BenchPoses:
        """Poses and twists of the benches carried by the given handles (:func:`dragon_mj.kinematics.poses.bench_poses`)."""
        return bench_poses(self.frames, xy_m, velocity_mps)

    def set_pose(self, poses: BenchPoses, column: int = 0, kinematics: bool = True) -> None:
        """Write one moment of ``poses`` into MuJoCo and run its kinematics.

        Benches beyond ``poses.benches`` keep their previous state; the head
        mocap follows the head bench's front handle.

        Args:
          poses: from :meth:`bench_poses`.
          column: which of its T moments.
          kinematics: run ``mj_kinematics`` (else only the state is written; :meth:`collide` needs no more).
        """
        k = poses.benches
        velocity = None if poses.planar_velocity is None else poses.planar_velocity[column]
        self._free_qpos[:k] = poses.free_qpos[column]
        qpos = poses.planar[column] - self._offset[:k]
        qvel = np.zeros((k, 3)) if velocity is None else velocity
        self.data.qpos[self._qpos_index[:qpos.size]] = qpos.reshape(-1)
        self.data.qvel[self._qvel_index[:qvel.size]] = qvel.reshape(-1)
        if self._mocap >= 0:
            head_angle = poses.angle_rad[0, column] + self.frames.axis_angle_rad[0]
            hx, hy = poses.head_front_m[column]
            self.data.mocap_pos[self._mocap] = (hx, hy, 0.0)
            self.data.mocap_quat[self._mocap] = (np.cos(head_angle / 2), 0.0, 0.0, np.sin(head_angle / 2))
        if kinematics:
            mujoco.mj_kinematics(self.model, self.data)

    def set_handles(self, xy_m: np.ndarray, velocity_mps: np.ndarray | None = None) -> None:
        """Pose every bench from its handle positions and run MuJoCo's kinematics.

        Args:
          xy_m: handle centres (m), shape (handles, 2).
          velocity_mps: handle velocity vectors (m/s), shape (handles, 2), or None for rest.
        """
        xy_m = np.asarray(xy_m, dtype=float)
        if xy_m.shape != (self.geometry.handles, 2):
            raise ValueError(f"expected handle positions of shape ({self.geometry.handles}, 2), got {xy_m.shape}")
        vel = None if velocity_mps is None else np.asarray(velocity_mps, dtype=float)[:, None]
        self.set_pose(self.bench_poses(xy_m[:, None], vel))

    # -- reading kinematics back --------------------------------------------------

    def handle_positions(self) -> np.ndarray:
        """Handle centres (m) read from MuJoCo's sites, shape (handles, 2).

        Handle 0 is the head's front site; handle k >= 1 is bench k-1's rear site.
        """
        xpos = self.data.site_xpos
        return np.vstack((xpos[self._front_site[:1], :2], xpos[self._rear_site, :2]))

    def handle_velocities(self) -> np.ndarray:
        """Handle velocity vectors (m/s) read from MuJoCo, shape (handles, 2).

        Runs ``mj_comPos`` and ``mj_comVel`` on the current state, then
        ``mj_objectVelocity`` on each handle site (world orientation); same
        numbering as :meth:`handle_positions`.
        """
        mujoco.mj_comPos(self.model, self.data)
        mujoco.mj_comVel(self.model, self.data)
        out = np.empty((len(self._handle_sites), 2))
        for row, site in enumerate(self._handle_sites):
            mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_SITE, int(site),
                                     self._velocity_buf, 0)
            out[row] = self._velocity_buf[3:5]
        return out

    def equality_residuals(self) -> EqualityResiduals:
        """MuJoCo's residuals of the handle links and the head mocap weld at the current pose.

        Runs ``mj_fwdPosition`` (which also refreshes the contact buffer) and
        reads ``efc_pos`` of the equality rows.

        Raises:
          ModelError: when the model lacks the weld or a link is not a connect.
        """
        m, d = self.model, self.data
        mujoco.mj_fwdPosition(m, d)
        rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
        ids, pos = d.efc_id[rows], d.efc_pos[rows]
        connect, weld = [], None
        for eq in range(m.neq):
            values = pos[ids == eq]
            if m.eq_type[eq] == mujoco.mjtEq.mjEQ_CONNECT:
                connect.append(values)
            elif m.eq_type[eq] == mujoco.mjtEq.mjEQ_WELD:
                weld = values
        if weld is None:
            raise ModelError("the model has no weld equality holding the head to its mocap body")
        if len(connect) != self.geometry.benches - 1 or any(v.shape != (3,) for v in connect):
            raise ModelError("every pair of neighbouring benches needs one active connect equality")
        return EqualityResiduals(np.array(connect), np.asarray(weld))

    # -- distances (the collision oracle) ------------------------------------------------

    @property
    def detection_m(self) -> float:
        """Detection distance of the contact buffers (m): summed margins and gaps of two boards (smallest)."""
        return self.oracle.detection_m

    def set_detection_distance(self, distance_m: float) -> None:
        """Make the contact buffers list every non-neighbour pair closer than ``distance_m`` (m).

        Sets each board's ``gap`` (in the model and in the oracle) so that margin plus gap, added
        over two boards, is ``distance_m``; the margins are left as in the model.

        Raises:
          ValueError: when ``distance_m`` is below the boards' summed margins.
        """
        if distance_m == self.oracle._detection_m:
            return
        self._set_model_gaps(self.oracle.set_detection_distance(distance_m))

    def set_board_gaps(self, gap_m) -> None:
        """Set every board's ``gap`` (m; one for all, or one per bench): pair (i, j) is then listed
        when closer than margin_i + gap_i + margin_j + gap_j.

        Raises:
          ValueError: when a gap is negative.
        """
        self._set_model_gaps(self.oracle.set_board_gaps(gap_m))

    def _set_model_gaps(self, gap: np.ndarray) -> None:
        # The midphase bounds each body by its body_margin, which the compiler
        # set from the geoms' margin + gap: keep it in step.
        self.model.geom_gap[self.board_geoms] = gap
        self.model.body_margin[self._bench_bodies] = np.maximum(self._other_margin, self.oracle.reach_m)

    def collide(self, exact_below_m: float = np.inf) -> None:
        """Find every non-neighbour pair closer than the detection distance, with its signed distance.

        The oracle (:class:`dragon_mj.driver.collision.CollisionOracle`) is posed as the dragon was last
        posed; read the result with :meth:`contacts`.

        Args:
          exact_below_m: only pairs whose enclosing capsules are closer than this (m) get
            ``mj_geomDistance``; the others keep their capsules' distance, a lower bound of theirs
            (``Contacts.exact`` tells which).
        """
        self.oracle.collide(self._free_qpos, exact_below_m)

    def contacts(self) -> Contacts:
        """Non-neighbour bench pairs closer than the detection distance, sorted by signed distance.

        As found by the last :meth:`collide`.
        """
        return self.oracle.contacts()

    def box_contacts(self) -> Contacts:
        """MuJoCo's own contact buffer for the boxes of the dragon model, one row per pair, smallest distance.

        Not exact for every pair (see :func:`dragon_mj.driver.collision.box_contacts`), which is why the
        searches use :meth:`collide` and :meth:`contacts`.
        """
        return box_contacts(self.model, self.data, self._bench_of_geom, self.geometry.benches, self.detection_m)

    def clearance(self) -> Clearance:
        """The signed clearance: smallest distance over listed non-neighbour pairs, and the pair.

        Call :meth:`collide` first. When no pair is within the detection
        distance the clearance is reported as that distance, with no pair.
        """
        return Clearance.of(self.contacts())

    def set_board_pose(self, poses: BenchPoses, column: int = 0) -> None:
        """Pose the oracle's boards (see :meth:`board_distance`) at one moment of ``poses``."""
        self.oracle.set_board_pose(poses.free_qpos[column])

    def board_distance(self, i: int, j: int, distmax_m: float = 1.0) -> float:
        """Like :meth:`pair_distance`, on the oracle's boards posed by :meth:`set_board_pose` (m)."""
        return self.oracle.board_distance(i, j, distmax_m)

    @property
    def board_fromto(self) -> np.ndarray:
        """The last :meth:`board_distance`'s witness segment (m): a point on board i, then one on board j (shape
        (6,), overwritten by the next call; meaningful where the distance was below its ``distmax_m``)."""
        return self.oracle.last_fromto

    def pair_distance(self, i: int, j: int, distmax_m: float = 1.0) -> float:
        """Signed distance (m) between the boards of benches ``i`` and ``j`` (0-based), by ``mj_geomDistance``.

        Args:
          i, j: bench indices.
          distmax_m: distances above this are reported as this (m).
        """
        return float(mujoco.mj_geomDistance(self.model, self.data, int(self.board_geoms[i]),
                                            int(self.board_geoms[j]), distmax_m, self._distance_buf))
