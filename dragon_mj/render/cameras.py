"""The stage's cameras: framing ``top``, moving the ``chase`` rig, projecting points, the visual options."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    import mujoco

CAMERAS = ("top", "chase")
CHASE_RIG = "chase_rig"
# Top camera framing: margin around every handle of the clip, as a fraction of the half extent.
TOP_MARGIN = 0.06


def frame_top_camera(model: "mujoco.MjModel", xy_m: np.ndarray, half_width_m: float, aspect: float,
                     look_height_m: float) -> None:
    """Move the ``top`` camera over the box of every handle in ``xy_m`` (m, shape (..., 2)).

    The camera keeps the stage's orientation (straight down); its height is the
    lowest that shows the box plus the board half width (m) and TOP_MARGIN on
    every side, above ``look_height_m`` (m); ``aspect`` is width / height.
    """
    cam = model.camera("top")
    points = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    half = (hi - lo) / 2 + half_width_m
    half *= 1.0 + TOP_MARGIN
    tan_half_fovy = math.tan(math.radians(float(cam.fovy[0])) / 2)
    distance = max(half[1], half[0] / aspect, 1.0) / tan_half_fovy
    cam.pos[:] = (centre[0], centre[1], look_height_m + distance)


def place_chase_rig(model: "mujoco.MjModel", data: "mujoco.MjData", xy_m: np.ndarray) -> None:
    """Put the chase rig on the head's front handle, turned to the head's heading (xy_m: handles (H, 2), m)."""
    mocap = int(model.body_mocapid[model.body(CHASE_RIG).id])
    heading = xy_m[0] - xy_m[1]
    yaw = math.atan2(heading[1], heading[0])
    data.mocap_pos[mocap] = (xy_m[0, 0], xy_m[0, 1], 0.0)
    data.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def project(model: "mujoco.MjModel", data: "mujoco.MjData", camera: str, points_m: np.ndarray,
            width: int, height: int) -> np.ndarray:
    """Pixel coordinates (column, row) of world points (m, shape (N, 3)) in ``camera``'s image (pixels).

    Uses the camera pose MuJoCo computed (``cam_xpos``, ``cam_xmat``, after
    ``mj_camlight``) and its vertical field of view; rows grow downward.
    Points behind the camera get NaN.
    """
    cam = model.camera(camera).id
    rot = data.cam_xmat[cam].reshape(3, 3)  # columns: camera x (right), y (up), z (backward)
    local = (np.asarray(points_m, dtype=float) - data.cam_xpos[cam]) @ rot
    depth = -local[:, 2]
    focal = (height / 2) / math.tan(math.radians(float(model.cam_fovy[cam])) / 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        col = width / 2 + focal * local[:, 0] / depth
        row = height / 2 - focal * local[:, 1] / depth
    out = np.column_stack((col, row))
    out[depth <= 0] = np.nan
    return out


def scene_option() -> "mujoco.MjvOption":
    """MuJoCo's default visual options (geom groups 0-2: boards of group 3 hidden), with no sites.

    The handle sites lie inside the handle cylinders; drawing them costs a
    sphere each (447 of them) and shows nothing.
    """
    import mujoco

    option = mujoco.MjvOption()
    option.sitegroup[:] = 0
    return option
