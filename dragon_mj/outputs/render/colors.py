"""The bench colours: speed over the head's on a scale fitted to the clip, the head, the tail, the touching pair.

x = bench speed / head speed. :class:`SpeedScale` maps the clip's own range of
x (the coil-in's 0.97..1.0 as much as the turn's 0.9..1.6) onto a sequential
blue-to-mint ramp, so every clip uses its whole ramp; the head, the tail and
the touching pair have colours outside the ramp (orange, violet, red).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dragon_mj.outputs.colors import CONTACT_RGBA, bench_speed_ratios

__all__ = ["CONTACT_RGBA", "CONTACT_TEXT_RGB", "HEAD_RGBA", "MIN_SPAN", "SPEED_COLOR_STOPS", "TAIL_RGBA", "SpeedScale",
           "bench_colors", "bench_speed_ratios", "rgb255"]

# The ramp along u in [0, 1]: slowest dark blue, through teal, to fastest pale mint.
SPEED_COLOR_STOPS = (
    (0.00, (0.26, 0.22, 0.62)),
    (0.25, (0.22, 0.40, 0.78)),
    (0.50, (0.16, 0.58, 0.70)),
    (0.75, (0.40, 0.80, 0.66)),
    (1.00, (0.86, 0.97, 0.84)),
)
# Colours of their own (RGBA in [0, 1]; the touching pair's is outputs.colors.CONTACT_RGBA).
HEAD_RGBA = (1.00, 0.62, 0.08, 1.0)
TAIL_RGBA = (0.78, 0.36, 0.90, 1.0)
# The smallest span of x a scale shows (a dragon whose benches all move at the head's speed).
MIN_SPAN = 1e-3


def rgb255(rgba) -> tuple[int, int, int]:
    """An RGBA in [0, 1] as RGB 0-255 (for text and legend swatches)."""
    return tuple(int(round(255 * c)) for c in rgba[:3])


CONTACT_TEXT_RGB = (255, 70, 60)  # the contact's red, lightened to read on the dark floor


@dataclasses.dataclass(frozen=True)
class SpeedScale:
    """A linear scale of speed ratio x from ``low`` (u = 0) to ``high`` (u = 1)."""

    low: float
    high: float

    @classmethod
    def fitted(cls, ratios: np.ndarray) -> "SpeedScale":
        """The scale from the smallest to the largest finite ratio, widened to at least MIN_SPAN about its middle."""
        values = np.asarray(ratios, dtype=float)
        values = values[np.isfinite(values)]
        if values.size == 0:
            return cls(1.0 - MIN_SPAN / 2, 1.0 + MIN_SPAN / 2)
        low, high = float(values.min()), float(values.max())
        if high - low < MIN_SPAN:
            mid = (low + high) / 2
            low, high = mid - MIN_SPAN / 2, mid + MIN_SPAN / 2
        return cls(low, high)

    def unit(self, ratio: np.ndarray) -> np.ndarray:
        """Position u in [0, 1] of speed ratios on the ramp."""
        return np.clip((np.asarray(ratio, dtype=float) - self.low) / (self.high - self.low), 0.0, 1.0)

    def colors(self, ratio: np.ndarray) -> np.ndarray:
        """RGBA in [0, 1] of speed ratios, shape ``ratio.shape + (4,)``."""
        u = self.unit(ratio)
        stops = np.array([s for s, _ in SPEED_COLOR_STOPS])
        ramp = np.array([c for _, c in SPEED_COLOR_STOPS])
        rgb = np.stack([np.interp(u, stops, ramp[:, k]) for k in range(3)], axis=-1)
        return np.concatenate((rgb, np.ones(rgb.shape[:-1] + (1,))), axis=-1)

    def ticks(self, most: int = 6) -> tuple[np.ndarray, list[str]]:
        """Round tick values inside the scale (1, 2 or 5 times a power of ten apart; 2 to ``most``) and labels."""
        span = self.high - self.low
        for exponent in range(math.floor(math.log10(span)) - 2, math.floor(math.log10(span)) + 2):
            for mantissa in (1, 2, 5):
                step = mantissa * 10.0 ** exponent
                values = np.arange(math.ceil(self.low / step - 1e-9), math.floor(self.high / step + 1e-9) + 1) * step
                if 2 <= values.size <= most:
                    decimals = max(0, -exponent)
                    return values, [f"{v:.{decimals}f}" for v in values]
        return np.array([self.low, self.high]), [f"{self.low:.4g}", f"{self.high:.4g}"]


def bench_colors(ratio: np.ndarray, scale: SpeedScale, contact: tuple[int, int] | None = None) -> np.ndarray:
    """RGBA of every bench (shape (benches, 4)) from its speed ratio (shape (benches,)).

    The head (first) and the tail (last) have their own colours; ``contact``
    (1-based benches) is the touching pair, drawn red over everything else.
    """
    rgba = scale.colors(ratio)
    rgba[0], rgba[-1] = HEAD_RGBA, TAIL_RGBA
    for b in contact or ():
        rgba[b - 1] = CONTACT_RGBA
    return rgba
