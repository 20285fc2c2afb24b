"""The figures' and the report page's speed colour map: each bench's speed over the head's on one fixed scale.

The videos fit their scale to each clip (:mod:`dragon_mj.outputs.render.colors`); a
figure or the page shows the coil-in and the turn-around side by side, so it
keeps one fixed diverging map, symmetric in log scale about x = 1:
t = sign(x-1) log10(1 + |x-1|/W) / log10(1 + S/W), clipped to [-1, 1], so that
both the coil-in's small differences (x within 3 % of 1) and the
turn-around's large ones (x up to about 1.6) read on it. The touching pair
is drawn in the videos' contact red.
"""

from __future__ import annotations

import math

import numpy as np

from dragon_mj.outputs.render.colors import CONTACT_RGBA, bench_speed_ratios

__all__ = ["CONTACT_RGBA", "SPEED_COLOR_STOPS", "bench_speed_ratios", "speed_colors", "speed_ratio_to_unit",
           "unit_to_speed_ratio"]

SPEED_RATIO_LINEAR_WIDTH = 1e-3  # W: |x - 1| below this is near-linear
SPEED_RATIO_SPAN = 1.0  # S: |x - 1| at the ends of the map (x = 0 and x = 2)
# Diverging colours along t: slower than the head blue, as fast light grey, faster orange to red.
SPEED_COLOR_STOPS = (
    (-1.0, (0.12, 0.30, 0.80)),
    (-0.5, (0.30, 0.62, 0.95)),
    (0.0, (0.93, 0.93, 0.90)),
    (0.5, (0.98, 0.60, 0.25)),
    (1.0, (0.85, 0.10, 0.12)),
)


def speed_ratio_to_unit(ratio: np.ndarray) -> np.ndarray:
    """Position t in [-1, 1] of speed ratios on the colour map (see the module docstring)."""
    d = np.asarray(ratio, dtype=float) - 1.0
    t = np.sign(d) * np.log10(1.0 + np.abs(d) / SPEED_RATIO_LINEAR_WIDTH)
    return np.clip(t / math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH), -1.0, 1.0)


def unit_to_speed_ratio(t: np.ndarray) -> np.ndarray:
    """Inverse of :func:`speed_ratio_to_unit` on [-1, 1]."""
    t = np.asarray(t, dtype=float)
    scale = math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH)
    return 1.0 + np.sign(t) * SPEED_RATIO_LINEAR_WIDTH * (10.0 ** (np.abs(t) * scale) - 1.0)


def speed_colors(ratio: np.ndarray) -> np.ndarray:
    """RGBA in [0, 1] of speed ratios (bench speed / head speed), shape ``ratio.shape + (4,)``."""
    t = speed_ratio_to_unit(ratio)
    stops = np.array([s for s, _ in SPEED_COLOR_STOPS])
    colors = np.array([c for _, c in SPEED_COLOR_STOPS])
    rgb = np.stack([np.interp(t, stops, colors[:, k]) for k in range(3)], axis=-1)
    return np.concatenate((rgb, np.ones(rgb.shape[:-1] + (1,))), axis=-1)
