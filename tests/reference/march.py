"""An arc-length march along any path: each handle found independently of dragon_mj.kinematics.chain."""

from __future__ import annotations

import numpy as np


# The march's bracket is cut into this many parts per round, down to WIDTH_M (m) or, far along the path,
# a few steps of the floats there.
SECTIONS = 64
WIDTH_M = 1e-13


def march_arclengths(path, head_s: float, distances, reach: float = 3.0) -> np.ndarray:
    """Independent of dragon_mj.kinematics.chain: each handle's arc length (m), found by stepping back along the arc
    length (1 cm steps, at most ``reach`` handle distances) to the first point farther than the handle
    distance, then cutting that bracket into ``SECTIONS`` parts at a time, keeping the part where the chord
    first exceeds the handle distance, down to ``WIDTH_M`` (or four float steps at that arc length)."""
    ahead, s, out = path.point(np.array(head_s)), head_s, [head_s]
    cuts = np.linspace(0.0, 1.0, SECTIONS + 1)
    for d in distances:
        steps = s - np.arange(1, int(reach * d / 0.01) + 2) * 0.01
        far = np.linalg.norm(path.point(steps) - ahead, axis=-1) > d
        if not np.any(far):
            raise ValueError(f"no point farther than {d} m within {reach} handle distances behind")
        k = int(np.argmax(far))
        lo, hi = steps[k], steps[k] + 0.01  # chord(lo) > d >= chord(hi)
        while hi - lo > max(WIDTH_M, 4 * np.spacing(abs(lo))):
            grid = lo + (hi - lo) * cuts
            far = np.linalg.norm(path.point(grid) - ahead, axis=-1) > d
            far[0], far[-1] = True, False
            m = int(np.flatnonzero(far)[-1])     # the last far point before the front: chord(m) > d >= chord(m+1)
            lo, hi = grid[m], grid[m + 1]
        s = 0.5 * (lo + hi)
        ahead = path.point(np.array(s))
        out.append(s)
    return np.array(out)


def march_chain(path, head_s: float, distances) -> np.ndarray:
    """The handles' points (m) of :func:`march_arclengths`."""
    return path.point(march_arclengths(path, head_s, distances))


def march_speed_ratios(path, head_s: float, distances) -> np.ndarray:
    """Every handle's speed over the head's, by the rigid-bench relation on the marched handles:
    v_rear = v_front (t_front . e) / (t_rear . e), e the bench's chord, t the path's unit tangents."""
    s = march_arclengths(path, head_s, distances)
    p, t = path.point(s), path.tangent(s)
    e = p[:-1] - p[1:]
    factor = np.abs(np.sum(t[:-1] * e, axis=1) / np.sum(t[1:] * e, axis=1))
    return np.concatenate(([1.0], np.cumprod(factor)))


def first_reach_max(path, front_s: float, span: float, step: float = 5e-3) -> tuple[float, float]:
    """The first local maximum of the distance from the point at arc length ``front_s`` (m), walking back along
    the path in ``step`` steps over ``span`` metres, refined by golden sections to 1e-12 m: (arc length behind
    the front (m), the distance (m)). The distance rises from 0 up to it, so a root at the handle distance d
    behind the front exists on that rise, the nearest one, exactly while this maximum reaches d."""
    front = path.point(np.array(front_s))
    back = np.arange(step, span, step)
    reach = np.linalg.norm(path.point(front_s - back) - front, axis=-1)
    k = int(np.flatnonzero(reach[1:] < reach[:-1])[0])      # the first step down

    def at(b: float) -> float:
        return float(np.linalg.norm(path.point(np.array(front_s - b)) - front))

    a, b, ratio = back[max(k - 1, 0)], back[k + 1], (np.sqrt(5.0) - 1.0) / 2.0
    while b - a > 1e-12:
        c, e = b - ratio * (b - a), a + ratio * (b - a)
        a, b = (a, e) if at(c) >= at(e) else (c, b)
    return 0.5 * (a + b), at(0.5 * (a + b))


def first_reach_exceeds(path, front_s: float, span: float, distance: float, step: float = 5e-3) -> bool:
    """Whether :func:`first_reach_max`'s maximum exceeds ``distance`` (m): decided by the samples when one of
    them before the first step down already does (a sample is at most the maximum), else by the maximum."""
    front = path.point(np.array(front_s))
    back = np.arange(step, span, step)
    reach = np.linalg.norm(path.point(front_s - back) - front, axis=-1)
    k = int(np.flatnonzero(reach[1:] < reach[:-1])[0])
    if reach[:k + 1].max() > distance:
        return True
    return first_reach_max(path, front_s, span, step)[1] > distance
