"""A dragon's planar bench geometry (sizes per bench) and a board's rectangle from its handles.

Pure numbers, no MuJoCo: :class:`DragonGeometry` is filled in from a compiled
model by :func:`dragon_mj.model.readback.read_geometry`. A board reaches
``front_reach_m`` beyond its front handle and ``rear_reach_m`` beyond its rear
one along its axis, and ``half_width_m`` to each side: :func:`board_frame` and
:func:`board_corner_xy` (the figures, the page and the scans' bounds all take
its outline from them).
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class DragonGeometry:
    """Planar geometry of every bench, front (head) to back (tail).

    Attributes:
      names: body names, ``head``, ``body_001``, ..., ``tail``.
      body_ids: MuJoCo body id of each bench.
      handle_distance_m: distance between a bench's front and rear handle centres.
      front_reach_m: how far the board reaches beyond the front handle, along the bench.
      rear_reach_m: how far the board reaches beyond the rear handle, along the bench.
      half_width_m: half the board width, each side of the bench axis.
    """

    names: tuple[str, ...]
    body_ids: np.ndarray
    handle_distance_m: np.ndarray
    front_reach_m: np.ndarray
    rear_reach_m: np.ndarray
    half_width_m: np.ndarray

    @property
    def benches(self) -> int:
        """Number of benches, head and tail included."""
        return len(self.names)

    @property
    def handles(self) -> int:
        """Number of handles: one more than the benches."""
        return len(self.names) + 1

    def first(self, benches: int) -> "DragonGeometry":
        """The geometry of the first ``benches`` benches (head first)."""
        return DragonGeometry(self.names[:benches], self.body_ids[:benches], self.handle_distance_m[:benches],
                              self.front_reach_m[:benches], self.rear_reach_m[:benches],
                              self.half_width_m[:benches])


def board_frame(front_m: np.ndarray, rear_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boards' unit axes (rear to front handle) and handle distances (m), from their handles (m, last axis
    x, y): shapes (..., 2) and (...)."""
    axis = front_m - rear_m
    length = np.hypot(axis[..., 0], axis[..., 1])
    return axis / length[..., None], length


def board_corner_xy(front_m: np.ndarray, rear_m: np.ndarray, unit: np.ndarray, front_reach_m, rear_reach_m,
                    half_width_m) -> list[tuple[np.ndarray, np.ndarray]]:
    """The four corners (x, y) (m) of boards' rectangles, counter-clockwise from the rear right one.

    Args:
      front_m, rear_m: the handles (m), shape (..., 2); unit: :func:`board_frame`'s axes.
      front_reach_m, rear_reach_m, half_width_m: the boards' sizes (m), broadcast against the leading axes.
    """
    ux, uy = unit[..., 0], unit[..., 1]
    tip_x, tip_y = front_m[..., 0] + front_reach_m * ux, front_m[..., 1] + front_reach_m * uy
    back_x, back_y = rear_m[..., 0] - rear_reach_m * ux, rear_m[..., 1] - rear_reach_m * uy
    side_x, side_y = half_width_m * uy, half_width_m * ux        # minus the half width times the left normal
    return [(back_x + side_x, back_y - side_y), (tip_x + side_x, tip_y - side_y),
            (tip_x - side_x, tip_y + side_y), (back_x - side_x, back_y + side_y)]


def board_corners(front_m: np.ndarray, rear_m: np.ndarray, unit: np.ndarray, front_reach_m, rear_reach_m,
                  half_width_m) -> np.ndarray:
    """:func:`board_corner_xy` as one array, shape (..., 4, 2)."""
    corners = board_corner_xy(front_m, rear_m, unit, front_reach_m, rear_reach_m, half_width_m)
    return np.stack([np.stack(xy, axis=-1) for xy in corners], axis=-2)
