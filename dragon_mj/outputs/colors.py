"""The colours the figures, the page and the videos share: speed over the head's, and the touching pair's red.

x = bench speed / head speed (:func:`bench_speed_ratios`). A figure or the page
shows the coil-in and the turn-around side by side, so it keeps one fixed
diverging map, symmetric in log scale about x = 1:
t = sign(x-1) log10(1 + |x-1|/W) / log10(1 + S/W), clipped to [-1, 1], so that
both the coil-in's small differences (x within 3 % of 1) and the
turn-around's large ones (x up to about 1.6) read on it. The videos fit their
own scale to each clip (:mod:`dragon_mj.outputs.render.colors`).
"""

from __future__ import annotations

import math

import numpy as np

# The touching pair (RGBA in [0, 1]), in the figures and the videos.
CONTACT_RGBA = (0.95, 0.06, 0.06, 1.0)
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


def bench_speed_ratios(speed_mps: np.ndarray) -> np.ndarray:
    """Each bench's speed over the head's, shape (benches, T), from handle speeds (m/s, shape (H, T)).

    A bench's speed is the mean of its two handles' speeds; the head's is its
    front handle's (handle 0). The problem's speeds are handle speeds; the
    board centre, on the chord inside the curve, would be slower by the cosine
    of half the bench's turn and colour the curvature rather than the speed.
    """
    speed_mps = np.asarray(speed_mps, dtype=float)
    return 0.5 * (speed_mps[:-1] + speed_mps[1:]) / speed_mps[:1]


def speed_ratio_to_unit(ratio: np.ndarray) -> np.ndarray:
    """Position t in [-1, 1] of speed ratios on the fixed colour map (see the module docstring)."""
    d = np.asarray(ratio, dtype=float) - 1.0
    t = np.sign(d) * np.log10(1.0 + np.abs(d) / SPEED_RATIO_LINEAR_WIDTH)
    return np.clip(t / math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH), -1.0, 1.0)


def unit_to_speed_ratio(t: np.ndarray) -> np.ndarray:
    """Inverse of :func:`speed_ratio_to_unit` on [-1, 1]."""
    t = np.asarray(t, dtype=float)
    scale = math.log10(1.0 + SPEED_RATIO_SPAN / SPEED_RATIO_LINEAR_WIDTH)
    return 1.0 + np.sign(t) * SPEED_RATIO_LINEAR_WIDTH * (10.0 ** (np.abs(t) * scale) - 1.0)


def speed_colors(ratio: np.ndarray) -> np.ndarray:
    """RGBA in [0, 1] of speed ratios (bench speed / head speed) on the fixed map, shape ``ratio.shape + (4,)``."""
    t = speed_ratio_to_unit(ratio)
    stops = np.array([s for s, _ in SPEED_COLOR_STOPS])
    colors = np.array([c for _, c in SPEED_COLOR_STOPS])
    rgb = np.stack([np.interp(t, stops, colors[:, k]) for k in range(3)], axis=-1)
    return np.concatenate((rgb, np.ones(rgb.shape[:-1] + (1,))), axis=-1)
