"""The stage's cameras: framing ``top``, moving the ``chase`` rig, projecting points, the visual options."""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # imported lazily: MuJoCo must not be imported before the GL backend is chosen
    import mujoco

CAMERAS = ("top", "chase")
# The site group of the handles, as the generator writes it (dragon_mj.model.design.HANDLE_GROUP; see
# scene_option).
HANDLE_GROUP = 2
CHASE_RIG = "chase_rig"
# Top camera framing: margin around the dragon, as a fraction of its half extent.
TOP_MARGIN = 0.06
# The top camera's zoom and pan are smoothed over this much video (s) either side of a frame.
TOP_SMOOTHING_S = 1.0
# The turn's top view: the turn-around disc and this many disc radii round its centre.
TURN_VIEW_RADII = 2.2


@dataclasses.dataclass(frozen=True)
class Region:
    """The part of the frame the dragon is framed in (pixels: left, top, right, bottom), clear of the legend."""

    left: float
    top: float
    right: float
    bottom: float


def _window(values: np.ndarray, half: int, reduce) -> np.ndarray:
    """``reduce`` over a window of ``2 * half + 1`` frames along axis 0 (edges repeated)."""
    if half <= 0 or len(values) < 2:
        return values
    padded = np.concatenate((np.repeat(values[:1], half, axis=0), values, np.repeat(values[-1:], half, axis=0)))
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * half + 1, axis=0)
    return reduce(windows, axis=-1)


def top_camera_track(lo_m: np.ndarray, hi_m: np.ndarray, half_width_m: float, width: int, height: int,
                     fovy_deg: float, region: Region, smooth_frames: int) -> np.ndarray:
    """Positions (x, y, height above the benches; m, shape (T, 3)) of the straight-down ``top`` camera.

    Frame k shows the box ``lo_m[k]``..``hi_m[k]`` (m, shape (T, 2)) grown by
    the board half width and TOP_MARGIN inside ``region`` of the image. The
    centre is a moving average over ``smooth_frames`` either side; the height is
    a moving average of a moving maximum over twice that, so it changes smoothly
    and is never below what frame k needs: the whole box is always in view.
    """
    lo, hi = np.asarray(lo_m, dtype=float), np.asarray(hi_m, dtype=float)
    centre = _window((lo + hi) / 2, smooth_frames, np.mean)
    half = (np.maximum(hi - centre, centre - lo) + half_width_m) * (1.0 + TOP_MARGIN)
    focal = (height / 2) / math.tan(math.radians(fovy_deg) / 2)
    region_w, region_h = region.right - region.left, region.bottom - region.top
    need = np.maximum(np.maximum(half[:, 0] / (region_w / 2), half[:, 1] / (region_h / 2)) * focal, 1.0)
    distance = _window(_window(need, 2 * smooth_frames, np.max), smooth_frames, np.mean)
    shift_col = (region.left + region.right) / 2 - width / 2
    shift_row = (region.top + region.bottom) / 2 - height / 2
    x = centre[:, 0] - shift_col * distance / focal
    y = centre[:, 1] + shift_row * distance / focal
    return np.column_stack((x, y, distance))


def set_top_camera(model: "mujoco.MjModel", position: np.ndarray, look_height_m: float) -> None:
    """Put the ``top`` camera at one row of :func:`top_camera_track` (m), above ``look_height_m`` (m)."""
    model.cam_pos[model.camera("top").id] = (position[0], position[1], look_height_m + position[2])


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


def scene_option(handles: bool = True) -> "mujoco.MjvOption":
    """MuJoCo's default visual options (geom groups 0-2: boards of group 3 hidden), with no sites but the
    handles (site group HANDLE_GROUP), and without those when ``handles`` is False.

    The handles, cylinder sites about 2 pixels across in a top view of the whole
    dragon, cost a fifth of the CPU renderer's time there; the chase camera and
    the contact's inset show them. The other sites (the head's mocap site) are
    not drawn.
    """
    import mujoco

    option = mujoco.MjvOption()
    option.sitegroup[:] = 0
    option.sitegroup[HANDLE_GROUP] = int(handles)
    return option


def zoom_camera(model: "mujoco.MjModel", centre_m: np.ndarray, half_height_m: float) -> "mujoco.MjvCamera":
    """A free camera straight down on ``centre_m`` (m, (x, y, z)) showing ``half_height_m`` (m) above and below
    it, oriented like ``top`` (image right +x, up +y): the contact inset."""
    import mujoco

    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = centre_m
    cam.azimuth, cam.elevation = 90.0, -90.0
    cam.distance = half_height_m / math.tan(math.radians(float(model.vis.global_.fovy)) / 2)
    return cam
