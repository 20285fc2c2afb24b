"""An arc-length march along any path: each handle found independently of dragon_mj.chain."""

from __future__ import annotations

import numpy as np


def march_chain(path, head_s: float, distances) -> np.ndarray:
    """Independent of dragon_mj.chain: each handle found by stepping back along the arc length (1 cm steps)
    to the first point farther than the handle distance, then bisecting in arc length."""
    points, s = [path.point(np.array(head_s))], head_s
    for d in distances:
        ahead = points[-1]
        steps = s - np.arange(1, int(3 * d / 0.01) + 2) * 0.01
        far = np.linalg.norm(path.point(steps) - ahead, axis=-1) > d
        k = int(np.argmax(far))
        lo, hi = steps[k], steps[k] + 0.01  # chord(lo) > d >= chord(hi)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if np.linalg.norm(path.point(np.array(mid)) - ahead) > d:
                lo = mid
            else:
                hi = mid
        s = 0.5 * (lo + hi)
        points.append(path.point(np.array(s)))
    return np.array(points)
