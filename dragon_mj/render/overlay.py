"""Text, the speed legend and the collision rings drawn into each frame (Pillow, which mediapy depends on)."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .colors import COLLISION_TEXT_RGB, speed_colors, speed_ratio_to_unit, unit_to_speed_ratio

# Speed ratios labelled on the legend, and those marked by a short unlabelled tick.
LEGEND_TICKS = (0.0, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0)
LEGEND_MINOR_TICKS = (0.999, 1.001)


class Overlay:
    """Draws the caption, the speed legend and the collision rings onto frames.

    Args:
      width, height: frame size (pixels); text and legend scale with the height.
    """

    def __init__(self, width: int, height: int):
        from PIL import ImageFont

        self.width, self.height = width, height
        self.font_px = max(9, round(height / 34))
        self.small_px = max(8, round(height / 44))
        try:
            self.font = ImageFont.load_default(size=self.font_px)
            self.small = ImageFont.load_default(size=self.small_px)
        except TypeError:  # Pillow without FreeType: the fixed bitmap font
            self.font = self.small = ImageFont.load_default()
        self.legend, self.legend_xy = self._legend()

    def _legend(self):
        """The legend as an RGBA image and its top-left position (right edge, vertically centred)."""
        from PIL import Image, ImageDraw

        pad = max(3, self.small_px // 2)
        bar_w = max(4, self.height // 45)
        bar_h = max(24, int(self.height * 0.5))
        labels = [f"{x:g}" for x in LEGEND_TICKS]
        probe = ImageDraw.Draw(Image.new("RGBA", (1, 1)))
        label_w = max(probe.textlength(s, font=self.small) for s in labels)
        titles = ("speed /", "head speed")
        title_w = max(probe.textlength(s, font=self.small) for s in titles)
        title_h = 2 * (self.small_px + 2)
        w = int(max(bar_w + pad + label_w, title_w) + 2 * pad + 1)
        h = int(title_h + bar_h + self.small_px + 2 * pad)
        img = Image.new("RGBA", (w, h), (0, 0, 0, 150))
        draw = ImageDraw.Draw(img)
        for k, s in enumerate(titles):
            draw.text((pad, pad + k * (self.small_px + 2)), s, font=self.small, fill=(255, 255, 255, 255))
        x0, y0 = pad, pad + title_h + self.small_px // 2
        # The bar, top = fastest (t = 1), bottom = slowest (t = -1).
        t = np.linspace(1.0, -1.0, bar_h)
        ratio = unit_to_speed_ratio(t)
        rgb = (speed_colors(ratio)[:, :3] * 255).astype(np.uint8)
        column = np.repeat(rgb[:, None, :], bar_w, axis=1)
        bar = Image.fromarray(np.dstack((column, np.full(column.shape[:2], 255, np.uint8))), "RGBA")
        img.paste(bar, (x0, y0))

        def y_of(x):
            return y0 + (1.0 - float(speed_ratio_to_unit(x))) / 2.0 * (bar_h - 1)

        for x in LEGEND_MINOR_TICKS:
            draw.line([(x0 + bar_w, y_of(x)), (x0 + bar_w + pad // 2 + 1, y_of(x))], fill=(255, 255, 255, 255))
        for x, s in zip(LEGEND_TICKS, labels):
            y = y_of(x)
            draw.line([(x0 + bar_w, y), (x0 + bar_w + pad, y)], fill=(255, 255, 255, 255))
            draw.text((x0 + bar_w + pad + 1, y), s, font=self.small, fill=(255, 255, 255, 255), anchor="lm")
        xy = (self.width - w - pad, max(0, (self.height - h) // 2))
        return img, xy

    def draw(self, pixels: np.ndarray, lines: Sequence[tuple[str, tuple[int, int, int]]],
             rings_px: np.ndarray | None = None, ring_radius_px: float = 0.0,
             labels: Sequence[tuple[str, np.ndarray]] = ()) -> np.ndarray:
        """The frame with ``lines`` (text, RGB) top left, the legend, rings round ``rings_px`` ((N, 2)),
        and each label (text, (column, row)) beside its point."""
        from PIL import Image, ImageDraw

        img = Image.fromarray(pixels)
        img.paste(self.legend, self.legend_xy, self.legend)
        draw = ImageDraw.Draw(img)
        stroke = max(1, self.font_px // 10)
        if rings_px is not None:
            r = max(ring_radius_px, 4.0)
            for col, row in rings_px:
                if np.isfinite(col) and np.isfinite(row):
                    draw.ellipse([col - r, row - r, col + r, row + r], outline=COLLISION_TEXT_RGB,
                                 width=max(1, stroke + 1))
        for text, (col, row) in labels:
            if np.isfinite(col) and np.isfinite(row):
                draw.text((col + self.small_px // 2, row - self.small_px // 2), text, font=self.small,
                          fill=(255, 255, 255), stroke_width=stroke, stroke_fill=(0, 0, 0), anchor="ld")
        x, y = self.font_px // 2, self.font_px // 3
        for text, color in lines:
            draw.text((x, y), text, font=self.font, fill=color, stroke_width=stroke, stroke_fill=(0, 0, 0))
            y += round(self.font_px * 1.25)
        return np.asarray(img)
