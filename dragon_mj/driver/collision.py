"""The collision oracle: signed distances between non-neighbour benches, from MuJoCo.

The oracle compiles two small models of its own from the dragon's boards, one body per bench in the
dragon's order (:mod:`dragon_mj.driver.oracle_models`): the **probe**, each board as the capsule that
encloses it, whose contact buffer lists the candidate pairs, and the **boards**, each board itself on a
mocap body, measured by ``mj_geomDistance``. :meth:`CollisionOracle.collide` poses both from free-joint
coordinates (``BenchPoses.free_qpos``), lists the pairs through the probe and measures them on the boards.

The MuJoCo workarounds, all in this module (corner-corner pairs, the GJK tolerance, the saturated
depth, the detection distance at run time, mocap bodies that never collide, the arena grown and the
pose collided again when a contact buffer fills): docs/proofs/oracle.md.

Benches are numbered 0 (head) .. N-1 (tail) here.
"""

from __future__ import annotations

import contextlib
import dataclasses
from typing import Iterator

import mujoco
import numpy as np

from dragon_mj.driver.oracle_models import boards_spec, pose_probe, probe_spec

# Tolerance of MuJoCo's convex collision (GJK) used by mj_geomDistance (dimensionless, as MuJoCo's).
CCD_TOLERANCE = 1e-12
# Doublings of the arena tried when a pose overflows it.
MAX_ARENA_GROWTH = 12


@contextlib.contextmanager
def _contact_full_handled():
    """While inside, MuJoCo's warnings are not printed or logged (MUJOCO_LOG.TXT in the working folder):
    the one the oracle meets, a full contact buffer, it handles itself by growing the arena; any other is
    raised."""
    previous = mujoco.get_mju_user_warning()
    seen = []
    mujoco.set_mju_user_warning(seen.append)
    try:
        yield
    finally:
        mujoco.set_mju_user_warning(previous)
    other = [m for m in seen if "Too many contacts" not in m]
    if other:
        raise RuntimeError(f"MuJoCo warned: {other[0]}")


@dataclasses.dataclass(frozen=True)
class Contacts:
    """Non-neighbour bench pairs closer than the detection distance, one row per pair.

    Attributes:
      benches: 0-based bench indices (i, j), i < j - 1, shape (n, 2), sorted by distance.
      distance_m: signed distance of each pair (m), negative for overlap, shape (n,).
      detection_m: the detection distance in force (m): every pair not listed is at least this far
        apart (the smallest over pairs when the boards' gaps differ, see :meth:`CollisionOracle.set_board_gaps`).
      exact: per pair, whether ``distance_m`` is its distance (True) or a lower bound of it (False,
        see :meth:`CollisionOracle.collide`); None when all are exact.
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

    @classmethod
    def of(cls, found: Contacts) -> "Clearance":
        """The closest pair of ``found`` (or the detection distance when none is listed)."""
        if found.distance_m.size == 0:
            return cls(found.detection_m, None, found.detection_m)
        i, j = found.benches[0]
        return cls(float(found.distance_m[0]), (int(i), int(j)), found.detection_m)


def buffer_pairs(data: mujoco.MjData, bench_of_geom: np.ndarray, benches: int) -> tuple[np.ndarray, np.ndarray]:
    """The distinct non-neighbour bench pairs (i < j) of a contact buffer and their smallest distances.

    Args:
      data: after ``mj_collision``.
      bench_of_geom: bench index of each geom of the model, -1 for geoms of no bench.
      benches: number of benches.

    Returns:
      pairs, shape (n, 2), in increasing (i, j) order, and each pair's smallest contact distance (m).
    """
    if data.ncon == 0:
        return np.empty((0, 2), dtype=int), np.empty(0)
    contact = data.contact
    bench = bench_of_geom[contact.geom]
    dist = contact.dist
    lo, hi = np.minimum(bench[:, 0], bench[:, 1]), np.maximum(bench[:, 0], bench[:, 1])
    keep = (lo >= 0) & (hi - lo >= 2)
    if not np.any(keep):
        return np.empty((0, 2), dtype=int), np.empty(0)
    key = lo[keep] * benches + hi[keep]
    dist = dist[keep]
    order = np.argsort(key, kind="stable")
    key, dist = key[order], dist[order]
    start = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    return np.column_stack(np.divmod(key[start], benches)), np.minimum.reduceat(dist, start)


def by_distance(pairs: np.ndarray, dist: np.ndarray, detection_m: float) -> Contacts:
    """The pairs as Contacts, sorted by distance (stable)."""
    order = np.argsort(dist, kind="stable")
    return Contacts(pairs[order], dist[order], detection_m)


def _check_buffer(data: mujoco.MjData, what: str) -> None:
    if data.warning[mujoco.mjtWarning.mjWARN_CONTACTFULL].number:
        raise RuntimeError(f"{what}: MuJoCo's contact buffer is full (its arena is too small); "
                           "raise ARENA_KIB_PER_BENCH in dragon_mj/model.py")


class CollisionOracle:
    """Signed distances between the boards of non-neighbour benches.

    Args:
      model: the compiled dragon model (its boards are copied).
      board_geoms: the board geom id of every bench, front to back.
      names: the bench names, front to back.
    """

    def __init__(self, model: mujoco.MjModel, board_geoms: np.ndarray, names: tuple[str, ...]):
        self.benches = len(names)
        self.margin_m = model.geom_margin[board_geoms].copy()
        self.reach_m = self.margin_m + model.geom_gap[board_geoms]
        self._detection_m: float | None = None
        self._contacts: Contacts | None = None
        self._distance_buf = np.zeros(6)
        self._spec = probe_spec(model, board_geoms, names)
        self.model = self._spec.compile()
        self.data = mujoco.MjData(self.model)
        boards = boards_spec(model, board_geoms, names)
        boards.option.ccd_tolerance = min(float(model.opt.ccd_tolerance), CCD_TOLERANCE)
        self.boards = boards.compile()
        self.boards_data = mujoco.MjData(self.boards)
        # Bench k is geom k and body k + 1 of both models (dragon_mj.driver.oracle_models).
        self._probes = self._boards = self._bench_of_geom = np.arange(self.benches)
        self._bodies = self._probes + 1
        self._fronts: int | None = None
        self._contype = self.model.geom_contype[self._probes].copy()
        # The probes as the dragon's boards are: each lists its pairs within the boards' margin plus gap, so
        # detection_m holds before any set_detection_distance (the probes had kept gaps of their own).
        self.set_board_gaps(self.reach_m - self.margin_m)

    # -- detection distance ----------------------------------------------------------

    @property
    def detection_m(self) -> float:
        """Detection distance (m): summed margins and gaps of two boards (the smallest such sum)."""
        if self._detection_m is None:
            part = np.sort(self.reach_m)
            self._detection_m = float(part[0] + part[1])
        return self._detection_m

    def set_detection_distance(self, distance_m: float) -> np.ndarray:
        """List every non-neighbour pair closer than ``distance_m`` (m); returns the boards' new gaps (m).

        Raises:
          ValueError: when ``distance_m`` is below the boards' summed margins.
        """
        gap = self.set_board_gaps(distance_m / 2.0 - self.margin_m)
        self._detection_m = float(distance_m)
        return gap

    def set_board_gaps(self, gap_m) -> np.ndarray:
        """Set every board's ``gap`` (m; one for all, or one per bench): pair (i, j) is then listed
        when closer than margin_i + gap_i + margin_j + gap_j. Returns the gaps, one per bench.

        Raises:
          ValueError: when a gap is negative.
        """
        gap = np.broadcast_to(np.asarray(gap_m, dtype=float), self.margin_m.shape)
        if np.any(gap < 0):
            raise ValueError("board gaps must be >= 0: the detection distance is below the boards' summed margins")
        self._detection_m = None
        self.reach_m = self.margin_m + gap
        self.model.geom_gap[self._probes] = gap
        self.model.body_margin[self._bodies] = self.reach_m
        return gap

    @contextlib.contextmanager
    def pairs_with_first(self, fronts: int) -> Iterator[None]:
        """While inside, :meth:`collide` lists only the pairs (i, j) with i < ``fronts``: the capsules behind
        the first ``fronts`` collide with those only (the probe's ``contype`` 0 behind them, ``conaffinity``
        1 everywhere)."""
        self._fronts = int(fronts)
        self._filter_pairs()
        try:
            yield
        finally:
            self._fronts = None
            self._filter_pairs()

    def _filter_pairs(self) -> None:
        """Set the probe's ``contype``: as compiled, or 0 behind the first ``_fronts`` capsules."""
        contype = self.model.geom_contype
        contype[self._probes] = self._contype
        if self._fronts is not None:
            contype[self._probes[self._fronts:]] = 0

    # -- posing and measuring ------------------------------------------------------------

    def set_board_pose(self, free_qpos: np.ndarray) -> None:
        """Pose the first K boards (free-joint coordinates, shape (K, 7), see ``BenchPoses.free_qpos``).

        Benches beyond K keep their previous pose.
        """
        k = len(free_qpos)
        self.boards_data.mocap_pos[:k, :2] = free_qpos[:, :2]
        self.boards_data.mocap_quat[:k] = free_qpos[:, 3:]
        mujoco.mj_kinematics(self.boards, self.boards_data)

    def board_distance(self, i: int, j: int, distmax_m: float = 1.0) -> float:
        """Signed distance (m) between the boards of benches ``i`` and ``j`` as posed, by ``mj_geomDistance``.

        Distances above ``distmax_m`` (m) read as ``distmax_m``.
        """
        return float(mujoco.mj_geomDistance(self.boards, self.boards_data, int(self._boards[i]),
                                            int(self._boards[j]), distmax_m, self._distance_buf))

    @property
    def last_fromto(self) -> np.ndarray:
        """The witness segment of the last :meth:`board_distance` (m), from board i to board j, shape (6,)."""
        return self._distance_buf

    def collide(self, free_qpos: np.ndarray, exact_below_m: float = np.inf) -> Contacts:
        """Every non-neighbour pair closer than the detection distance, with its signed distance.

        Args:
          free_qpos: every bench's pose as free-joint coordinates, shape (N, 7) (``BenchPoses.free_qpos``).
          exact_below_m: only pairs whose capsules are closer than this (m) get ``mj_geomDistance``;
            the others keep their capsules' distance, a lower bound of theirs (``Contacts.exact``).

        Returns:
          the pairs, sorted by distance (also kept for :meth:`contacts`).
        """
        with _contact_full_handled():
            for _ in range(MAX_ARENA_GROWTH):
                pose_probe(self.model, free_qpos)
                mujoco.mj_kinematics(self.model, self.data)
                try:
                    mujoco.mj_collision(self.model, self.data)
                except mujoco.FatalError as err:
                    # The narrow phase's scratch space comes from the same arena.
                    if "mj_stackAlloc" not in str(err):
                        raise
                    self._grow_arena()
                    continue
                if not self.data.warning[mujoco.mjtWarning.mjWARN_CONTACTFULL].number:
                    break
                self._grow_arena()
            else:
                raise RuntimeError("the collision oracle's arena kept overflowing")
        detection = self.detection_m
        pairs, dist = buffer_pairs(self.data, self._bench_of_geom, self.benches)
        pair_detection = self.reach_m[pairs[:, 0]] + self.reach_m[pairs[:, 1]]
        exact = dist < exact_below_m
        if np.any(exact):
            self.set_board_pose(free_qpos)
            for k in np.flatnonzero(exact):
                dist[k] = mujoco.mj_geomDistance(self.boards, self.boards_data, int(self._boards[pairs[k, 0]]),
                                                 int(self._boards[pairs[k, 1]]), float(pair_detection[k]),
                                                 self._distance_buf)
        keep = dist < pair_detection
        order = np.argsort(dist[keep], kind="stable")
        self._contacts = Contacts(pairs[keep][order], dist[keep][order], detection,
                                  None if np.all(exact) else exact[keep][order])
        return self._contacts

    def _grow_arena(self) -> None:
        """Compile the oracle again with twice the arena, keeping the gaps set at run time."""
        gap, margin = self.model.geom_gap.copy(), self.model.body_margin.copy()
        self._spec.memory = 2 * self.model.narena
        self.model = self._spec.compile()
        self.model.geom_gap[:], self.model.body_margin[:] = gap, margin
        self._filter_pairs()
        self.data = mujoco.MjData(self.model)

    def contacts(self) -> Contacts:
        """The pairs found by the last :meth:`collide`."""
        if self._contacts is None:
            raise RuntimeError("call collide() after posing the dragon, then contacts()")
        return self._contacts


def box_contacts(model: mujoco.MjModel, data: mujoco.MjData, bench_of_geom: np.ndarray, benches: int,
                 detection_m: float) -> Contacts:
    """MuJoCo's own contact buffer of a posed dragon's boxes (``mj_collision``), one row per pair, by distance.

    Exact for a pair whose closest features are a corner and a side; a pair whose closest features are
    two corners is missing or listed with too large a distance (see the module docstring), which is why
    the searches use :class:`CollisionOracle`.
    """
    mujoco.mj_collision(model, data)
    _check_buffer(data, "the dragon model")
    return by_distance(*buffer_pairs(data, bench_of_geom, benches), detection_m)
