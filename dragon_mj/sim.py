"""The MuJoCo driver: puts the dragon where the kinematics says, and reads MuJoCo back.

The dancers carry the handles on the path, so the driver is kinematic: for
each moment it sets the head mocap pose and every bench's free-joint pose
(from its two handles) and velocity (from the handle velocities), then runs
MuJoCo's kinematics. The maths lives in :mod:`dragon_mj.chain`; this module
only sets MuJoCo state and reads MuJoCo results: handle positions and
velocities, the residuals of the equality constraints, and the signed
distances between non-neighbour benches (the contact buffer, with a
detection distance set at run time, and ``mj_geomDistance`` for one pair).

Benches are numbered 0 (head) .. N-1 (tail) in this module; the searches
report them 1-based.

MuJoCo semantics used here (3.9 and later): a geom's ``margin`` and ``gap``
add over the two geoms of a pair, and a pair enters ``mjData.contact`` when
its distance is below the summed margin plus gap. The boards have margin 0,
so a contact closer than the summed gap is listed, marked excluded (``gap``
contacts take no part in the dynamics, which this driver never steps). The
compiler also folds margin + gap into each body's ``body_margin`` (the
midphase's bound), so a gap changed at run time must change it too.

Three things measured on MuJoCo 4.0.1 shape this module:

* The box-box collider of the contact buffer is exact when the closest
  features of two boards are a corner and a side, but a pair whose closest
  features are a corner of each is missing or listed too far. The pairs are
  therefore found on a probe model of capsules enclosing the boards
  (capsule-capsule is exact), and measured on the boards by ``mj_geomDistance``.
* ``mj_geomDistance`` runs the native GJK for two boxes; at MuJoCo's default
  ``ccd_tolerance`` (1e-6) it reads 0 for gaps of a few 1e-9 m. The model's
  tolerance is tightened to ``CCD_TOLERANCE``.
* Box-box penetration deeper than the thinner box reads as that thickness
  along z; the generated boards are 2 m tall, so in-plane depths are true
  far beyond any overlap a search meets.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np

from .geometry import DragonGeometry, ModelError, read_geometry
from .loading import load_model


# Tolerance of MuJoCo's convex collision (GJK) used by mj_geomDistance (dimensionless, as MuJoCo's).
CCD_TOLERANCE = 1e-12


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
class BenchPoses:
    """Planar poses and twists of the first K benches at T moments.

    Attributes:
      origin_m: world position of each bench's body frame origin (m), shape (K, T, 2).
      angle_rad: rotation of each body frame about z (rad), shape (K, T).
      linear_mps: velocity of the body origin (m/s), shape (K, T, 2), or None at rest.
      omega_radps: angular velocity about z (rad/s), shape (K, T), or None at rest.
      head_front_m: the head's front handle (m), where the mocap goes, shape (T, 2).
      qpos: the free joints' coordinates, shape (T, K, 7).
      qvel: the free joints' velocities, shape (T, K, 6), or None at rest.
    """

    origin_m: np.ndarray
    angle_rad: np.ndarray
    linear_mps: np.ndarray | None
    omega_radps: np.ndarray | None
    head_front_m: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray | None

    @property
    def benches(self) -> int:
        """Number of benches posed (a prefix of the dragon, from the head)."""
        return self.angle_rad.shape[0]


@dataclasses.dataclass(frozen=True)
class Contacts:
    """Non-neighbour bench pairs closer than the detection distance, one row per pair.

    Attributes:
      benches: 0-based bench indices (i, j), i < j - 1, shape (n, 2), sorted by distance.
      distance_m: signed distance of each pair (m), negative for overlap, shape (n,).
      detection_m: the detection distance in force (m): every pair not listed is at least this far
        apart (the smallest over pairs when the boards' gaps differ, see :meth:`DragonSim.set_board_gaps`).
      exact: per pair, whether ``distance_m`` is its distance (True) or a lower bound of it (False,
        see :meth:`DragonSim.collide`); None when all are exact.
    """

    benches: np.ndarray
    distance_m: np.ndarray
    detection_m: float
    exact: np.ndarray | None = None


@dataclasses.dataclass(frozen=True)
class Clearance:
    """The smallest signed distance between non-neighbour benches.

    Attributes:
      distance_m: the smallest listed distance (m), or ``detection_m`` when no pair is listed.
      benches: the 0-based pair (i, j) at that distance, or None when no pair is listed.
      detection_m: the detection distance in force (m).
    """

    distance_m: float
    benches: tuple[int, int] | None
    detection_m: float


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


class DragonSim:
    """A compiled dragon model, its data and the bench geometry read from it.

    Handles are numbered front to back: handle k is bench k's front handle
    and bench k-1's rear handle (bench 0 is the head).

    Args:
      model: the compiled dragon model.

    Raises:
      ModelError: when a bench lacks its free joint, sites or board.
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
        # Every bench's 7 coordinates and 6 velocities, front to back (a slice when contiguous).
        self._qpos_index = _as_slice_if_contiguous((self._qpos[:, None] + np.arange(7)).ravel())
        self._qvel_index = _as_slice_if_contiguous((self._qvel[:, None] + np.arange(6)).ravel())
        self._front_site = np.array([model.site(f"{n}_front").id for n in names])
        self._rear_site = np.array([model.site(f"{n}_rear").id for n in names])
        self._handle_sites = np.concatenate((self._front_site[:1], self._rear_site))
        # Handle sites in each body's frame (planar part), and each bench's
        # local axis angle (rear -> front).
        self._front_local = model.site_pos[self._front_site][:, :2].copy()
        rear_local = model.site_pos[self._rear_site][:, :2]
        axis = self._front_local - rear_local
        self._axis_angle = np.arctan2(axis[:, 1], axis[:, 0])
        mocap_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "head_mocap")
        self._mocap = int(model.body_mocapid[mocap_body]) if mocap_body >= 0 else -1
        self.board_geoms = np.array([model.geom(f"{n}_board").id for n in names])
        self._bench_of_geom = np.full(model.ngeom, -1, dtype=int)
        self._bench_of_geom[self.board_geoms] = np.arange(len(names))
        self._margin_m = model.geom_margin[self.board_geoms].copy()
        self._bench_bodies = model.geom_bodyid[self.board_geoms].copy()
        # Largest margin + gap of each bench body's other collision geoms (none in the generated model).
        self._other_margin = np.zeros(len(names))
        for k, body in enumerate(self._bench_bodies):
            for g in range(model.body_geomadr[body], model.body_geomadr[body] + model.body_geomnum[body]):
                if g != self.board_geoms[k] and (model.geom_contype[g] or model.geom_conaffinity[g]):
                    self._other_margin[k] = max(self._other_margin[k], model.geom_margin[g] + model.geom_gap[g])
        self._distance_buf = np.zeros(6)
        self._contacts: Contacts | None = None
        self._detection_m: float | None = None
        self._reach_m = self._margin_m + model.geom_gap[self.board_geoms]
        self._posed = True
        # mj_geomDistance runs MuJoCo's native GJK for two boxes; with the default
        # ccd_tolerance (1e-6) it reads 0 for gaps of a few 1e-9 m. Tightened, it
        # agrees with the box-box collision of the contact buffer to rounding.
        model.opt.ccd_tolerance = min(float(model.opt.ccd_tolerance), CCD_TOLERANCE)
        self._probe, self._probe_data = self._make_probe()
        self._boards_model, self._boards_data = self._make_boards()
        self._velocity_buf = np.zeros(6)

    @classmethod
    def from_xml_path(cls, path: str | Path) -> "DragonSim":
        """Load and compile a dragon MJCF file."""
        return cls(load_model(path))

    # -- posing -----------------------------------------------------------------

    def bench_poses(self, xy_m: np.ndarray, velocity_mps: np.ndarray | None = None) -> BenchPoses:
        """Poses and twists of the benches carried by the given handles (no MuJoCo call).

        Args:
          xy_m: handle centres (m), shape (K+1, ..., 2) for the first K benches (K+1 handles).
          velocity_mps: handle velocity vectors (m/s), same shape, or None for rest.

        Returns:
          the bench poses, with the handle axes' trailing shape (...) flattened to T.
        """
        xy_m = np.asarray(xy_m, dtype=float)
        xy = xy_m.reshape(xy_m.shape[0], -1, 2)
        k = xy.shape[0] - 1
        if not 1 <= k <= self.geometry.benches:
            raise ValueError(f"need 2 to {self.geometry.handles} handles, got {xy.shape[0]}")
        front, rear = xy[:-1], xy[1:]
        bench = front - rear
        angle = np.arctan2(bench[..., 1], bench[..., 0]) - self._axis_angle[:k, None]
        c, s = np.cos(angle), np.sin(angle)
        fx, fy = self._front_local[:k, 0, None], self._front_local[:k, 1, None]
        origin = front - np.stack((c * fx - s * fy, s * fx + c * fy), axis=-1)
        qpos = np.zeros((xy.shape[1], k, 7))
        qpos[..., 0] = origin[..., 0].T
        qpos[..., 1] = origin[..., 1].T
        qpos[..., 3] = np.cos(angle / 2).T
        qpos[..., 6] = np.sin(angle / 2).T
        if velocity_mps is None:
            return BenchPoses(origin, angle, None, None, xy[0], qpos, None)
        vel = np.asarray(velocity_mps, dtype=float).reshape(xy.shape)
        vf, vr = vel[:-1], vel[1:]
        length2 = bench[..., 0] ** 2 + bench[..., 1] ** 2
        # Planar rigid motion: omega = ((v_f - v_r) x (f - r)) / |f - r|^2 (z component).
        dv = vf - vr
        omega = (bench[..., 0] * dv[..., 1] - bench[..., 1] * dv[..., 0]) / length2
        arm = origin - front
        lin = vf + omega[..., None] * np.stack((-arm[..., 1], arm[..., 0]), axis=-1)
        qvel = np.zeros((xy.shape[1], k, 6))
        qvel[..., 0] = lin[..., 0].T
        qvel[..., 1] = lin[..., 1].T
        # A free joint's angular velocity is in the body frame; about z it is the world's.
        qvel[..., 5] = omega.T
        return BenchPoses(origin, angle, lin, omega, xy[0], qpos, qvel)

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
        self.data.qpos[self._qpos_index[:7 * k]] = poses.qpos[column].reshape(-1)
        qvel = 0.0 if poses.qvel is None else poses.qvel[column].reshape(-1)
        self.data.qvel[self._qvel_index[:6 * k]] = qvel
        if self._mocap >= 0:
            head_angle = poses.angle_rad[0, column] + self._axis_angle[0]
            hx, hy = poses.head_front_m[column]
            self.data.mocap_pos[self._mocap] = (hx, hy, 0.0)
            self.data.mocap_quat[self._mocap] = (np.cos(head_angle / 2), 0.0, 0.0, np.sin(head_angle / 2))
        self._posed = kinematics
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

    # -- distances -------------------------------------------------------------------

    @property
    def detection_m(self) -> float:
        """Detection distance of the contact buffers (m): summed margins and gaps of two boards (smallest)."""
        if self._detection_m is None:
            part = np.sort(self._margin_m + self.model.geom_gap[self.board_geoms])
            self._detection_m = float(part[0] + part[1])
        return self._detection_m

    def set_detection_distance(self, distance_m: float) -> None:
        """Make the contact buffers list every non-neighbour pair closer than ``distance_m`` (m).

        Sets each board's ``gap`` (in the model and in the probe, see
        :meth:`collide`) so that margin plus gap, added over two boards, is
        ``distance_m``; the margins are left as in the model.

        Raises:
          ValueError: when ``distance_m`` is below the boards' summed margins.
        """
        if distance_m == self._detection_m:
            return
        self.set_board_gaps(distance_m / 2.0 - self._margin_m)
        self._detection_m = float(distance_m)

    def set_board_gaps(self, gap_m) -> None:
        """Set every board's ``gap`` (m; one for all, or one per bench): pair (i, j) is then listed
        when closer than margin_i + gap_i + margin_j + gap_j.

        Raises:
          ValueError: when a gap is negative.
        """
        gap = np.broadcast_to(np.asarray(gap_m, dtype=float), self._margin_m.shape)
        if np.any(gap < 0):
            raise ValueError("board gaps must be >= 0: the detection distance is below the boards' summed margins")
        self._detection_m = None
        self._reach_m = self._margin_m + gap
        # The midphase bounds each body by its body_margin, which the compiler
        # set from the geoms' margin + gap: keep it in step.
        self.model.geom_gap[self.board_geoms] = gap
        self.model.body_margin[self._bench_bodies] = np.maximum(self._other_margin, self._reach_m)
        self._probe.geom_gap[self._probe_boards] = gap
        self._probe.body_margin[self._probe_bodies] = self._reach_m

    def _make_boards(self) -> tuple[mujoco.MjModel, mujoco.MjData]:
        """A model of the boards alone, as in the model (boxes), one free body per bench in the same order.

        ``mj_kinematics`` on it is a third of the full model's, for posing many
        moments when only board distances are wanted (:meth:`board_distance`).
        """
        m = self.model
        spec = mujoco.MjSpec()
        spec.modelname = "bench_dragon_boards"
        spec.option.gravity = [0.0, 0.0, 0.0]
        spec.option.ccd_tolerance = float(m.opt.ccd_tolerance)
        names = self.geometry.names
        for k, name in enumerate(names):
            g = int(self.board_geoms[k])
            body = spec.worldbody.add_body(name=name)
            body.add_freejoint()
            body.add_geom(name=f"{name}_board", type=mujoco.mjtGeom.mjGEOM_BOX, size=m.geom_size[g].copy(),
                          pos=m.geom_pos[g].copy(), quat=m.geom_quat[g].copy(), contype=0, conaffinity=0)
        boards = spec.compile()
        self._boards_geoms = np.array([boards.geom(f"{n}_board").id for n in names])
        return boards, mujoco.MjData(boards)

    def set_board_pose(self, poses: BenchPoses, column: int = 0) -> None:
        """Pose the boards-only model (see :meth:`board_distance`) at one moment of ``poses``."""
        k = poses.benches
        self._boards_data.qpos[:7 * k] = poses.qpos[column].reshape(-1)
        mujoco.mj_kinematics(self._boards_model, self._boards_data)

    def board_distance(self, i: int, j: int, distmax_m: float = 1.0) -> float:
        """Like :meth:`pair_distance`, on the boards-only model posed by :meth:`set_board_pose` (m)."""
        return float(mujoco.mj_geomDistance(self._boards_model, self._boards_data, int(self._boards_geoms[i]),
                                            int(self._boards_geoms[j]), distmax_m, self._distance_buf))

    def _make_probe(self) -> tuple[mujoco.MjModel, mujoco.MjData]:
        """A model of the boards alone, each as the capsule that encloses it (its stadium in the plane).

        A board of half length a and half width w lies inside the capsule of
        radius w around its axis segment of half length a, so two boards are
        at least as far apart as their capsules: every pair closer than the
        detection distance has its capsules in the probe's contact buffer.
        One free body per bench, in the same order (so its qpos is the
        benches' qpos), neighbours excluded, nothing else: MuJoCo collides it
        faster than the full model.
        """
        m = self.model
        spec = mujoco.MjSpec()
        spec.modelname = "bench_dragon_probe"
        spec.option.gravity = [0.0, 0.0, 0.0]
        names = self.geometry.names
        for k, name in enumerate(names):
            g = int(self.board_geoms[k])
            half_length, half_width = float(m.geom_size[g, 0]), float(m.geom_size[g, 1])
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, m.geom_quat[g])
            axis = rot.reshape(3, 3)[:, 0] * half_length
            body = spec.worldbody.add_body(name=name)
            body.add_freejoint()
            capsule = body.add_geom(name=f"{name}_probe", type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                                    size=[half_width, 0.0, 0.0], margin=float(m.geom_margin[g]))
            capsule.fromto = np.concatenate((m.geom_pos[g] - axis, m.geom_pos[g] + axis))
        for front, rear in zip(names[:-1], names[1:]):
            spec.add_exclude(bodyname1=front, bodyname2=rear)
        probe = spec.compile()
        self._probe_boards = np.array([probe.geom(f"{n}_probe").id for n in names])
        self._probe_bodies = probe.geom_bodyid[self._probe_boards].copy()
        self._bench_of_probe_geom = np.full(probe.ngeom, -1, dtype=int)
        self._bench_of_probe_geom[self._probe_boards] = np.arange(len(names))
        return probe, mujoco.MjData(probe)

    def collide(self, exact_below_m: float = np.inf) -> None:
        """Find every non-neighbour pair closer than the detection distance, with its signed distance.

        MuJoCo's box-box collider lists two boards whose closest features
        are a corner of each (in the plane) late or not at all, and then with
        too large a distance (see :meth:`box_contacts`). So the pairs come
        from the contact buffer of a probe copy of the model whose boards are
        their enclosing capsules (capsule-capsule is exact), and a listed
        pair's distance from ``mj_geomDistance`` on the boards themselves.
        Call after posing; read the result with :meth:`contacts`.

        Args:
          exact_below_m: only pairs whose capsules are closer than this (m)
            get ``mj_geomDistance``; the others keep their capsules' distance,
            a lower bound of theirs (``Contacts.exact`` tells which).
        """
        probe, pdata = self._probe, self._probe_data
        pdata.qpos[:] = self.data.qpos[self._qpos_index[:pdata.qpos.size]]
        mujoco.mj_kinematics(probe, pdata)
        mujoco.mj_collision(probe, pdata)
        detection = self.detection_m
        pairs, dist = self._buffer_pairs(pdata, self._bench_of_probe_geom)
        pair_detection = self._reach_m[pairs[:, 0]] + self._reach_m[pairs[:, 1]]
        exact = dist < exact_below_m
        if np.any(exact):
            # The boards, posed like the probe, on the boards-only model (its kinematics is lighter).
            bdata = self._boards_data
            bdata.qpos[:] = pdata.qpos
            mujoco.mj_kinematics(self._boards_model, bdata)
            geoms = self._boards_geoms
            for k in np.flatnonzero(exact):
                dist[k] = mujoco.mj_geomDistance(self._boards_model, bdata, int(geoms[pairs[k, 0]]),
                                                 int(geoms[pairs[k, 1]]), float(pair_detection[k]),
                                                 self._distance_buf)
        keep = dist < pair_detection
        order = np.argsort(dist[keep], kind="stable")
        self._contacts = Contacts(pairs[keep][order], dist[keep][order], detection,
                                  None if np.all(exact) else exact[keep][order])

    def _buffer_pairs(self, data: mujoco.MjData, bench_of_geom: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The distinct non-neighbour bench pairs (i < j) of a contact buffer and their smallest distances."""
        n = data.ncon
        if n == 0:
            return np.empty((0, 2), dtype=int), np.empty(0)
        contact = data.contact
        bench = bench_of_geom[contact.geom]
        dist = contact.dist
        lo, hi = np.minimum(bench[:, 0], bench[:, 1]), np.maximum(bench[:, 0], bench[:, 1])
        keep = (lo >= 0) & (hi - lo >= 2)
        if not np.any(keep):
            return np.empty((0, 2), dtype=int), np.empty(0)
        key = lo[keep] * self.geometry.benches + hi[keep]
        dist = dist[keep]
        order = np.argsort(key, kind="stable")
        key, dist = key[order], dist[order]
        start = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
        return np.column_stack(np.divmod(key[start], self.geometry.benches)), np.minimum.reduceat(dist, start)

    def contacts(self) -> Contacts:
        """Non-neighbour bench pairs closer than the detection distance, sorted by signed distance.

        As found by the last :meth:`collide`.
        """
        if self._contacts is None:
            raise RuntimeError("call collide() after posing the dragon, then contacts()")
        return self._contacts

    def box_contacts(self) -> Contacts:
        """MuJoCo's own contact buffer for the boxes (``mj_collision``), one row per pair, smallest distance.

        Exact for a pair whose closest features are a corner and a side; a
        pair whose closest features are two corners is missing or listed
        with too large a distance (MuJoCo's box-box collider), which is why
        the searches use :meth:`collide` and :meth:`contacts`.
        """
        mujoco.mj_collision(self.model, self.data)
        n = self.data.ncon
        detection = self.detection_m
        if n == 0:
            return Contacts(np.empty((0, 2), dtype=int), np.empty(0), detection)
        bench = self._bench_of_geom[self.data.contact.geom]
        dist = self.data.contact.dist
        lo, hi = np.minimum(bench[:, 0], bench[:, 1]), np.maximum(bench[:, 0], bench[:, 1])
        keep = (lo >= 0) & (hi - lo >= 2)
        lo, hi, dist = lo[keep], hi[keep], dist[keep]
        key = lo * self.geometry.benches + hi
        order = np.lexsort((dist, key))
        key, first = np.unique(key[order], return_index=True)
        dist = dist[order][first]
        by_distance = np.argsort(dist, kind="stable")
        pairs = np.column_stack(np.divmod(key[by_distance], self.geometry.benches))
        return Contacts(pairs, dist[by_distance], detection)

    def clearance(self) -> Clearance:
        """The signed clearance: smallest distance over listed non-neighbour pairs, and the pair.

        Call :meth:`collide` first. When no pair is within the detection
        distance the clearance is reported as that distance, with no pair.
        """
        found = self.contacts()
        if found.distance_m.size == 0:
            return Clearance(found.detection_m, None, found.detection_m)
        i, j = found.benches[0]
        return Clearance(float(found.distance_m[0]), (int(i), int(j)), found.detection_m)

    def pair_distance(self, i: int, j: int, distmax_m: float = 1.0) -> float:
        """Signed distance (m) between the boards of benches ``i`` and ``j`` (0-based), by ``mj_geomDistance``.

        Args:
          i, j: bench indices.
          distmax_m: distances above this are reported as this (m).
        """
        return float(mujoco.mj_geomDistance(self.model, self.data, int(self.board_geoms[i]),
                                            int(self.board_geoms[j]), distmax_m, self._distance_buf))
