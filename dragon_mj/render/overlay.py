"""What is drawn over each frame with Pillow: the caption, the speed legend, head and tail labels, the rings
round the touching pair and the zoomed inset of their contact.

Every size is a fraction of the frame height, with a floor that keeps text
readable at 640x360 (about 12 pixels). The legend sits at the right edge and
the inset at the bottom left; :meth:`Overlay.region` is the rest, where the
top camera frames the dragon, so no bench is drawn under either.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .cameras import Region
from .colors import CONTACT_RGBA, CONTACT_TEXT_RGB, HEAD_RGBA, TAIL_RGBA, SpeedScale, rgb255

WHITE = (255, 255, 255, 255)
# The inset's side as a fraction of the frame height, and the world span (m) it shows.
INSET_FRACTION = 0.30
INSET_SPAN_M = 3.0


class Overlay:
    """Draws the caption, the legend, labels, rings and the inset onto frames.

    Args:
      width, height: frame size (pixels).
      scale: the clip's speed scale (the legend's bar and ticks).
      inset: whether frames may carry the contact inset (its corner is then kept clear of the dragon).
    """

    def __init__(self, width: int, height: int, scale: SpeedScale, inset: bool = False):
        from PIL import ImageFont

        self.width, self.height, self.scale, self.inset = width, height, scale, inset
        self.font_px = max(13, round(height / 28))
        self.small_px = max(12, round(height / 34))
        self.pad = max(4, round(height / 90))
        self.stroke = max(1, round(self.font_px / 12))
        try:
            self.font = ImageFont.load_default(size=self.font_px)
            self.small = ImageFont.load_default(size=self.small_px)
        except TypeError:  # Pillow without FreeType: the fixed bitmap font
            self.font = self.small = ImageFont.load_default()
        self.inset_px = int(round(height * INSET_FRACTION))
        self.legend, self.legend_xy = self._legend(with_contact=inset)

    def region(self) -> Region:
        """The part of the frame clear of the legend (and of the inset's column when there is one)."""
        left = self.inset_px + 2 * self.pad if self.inset else 0
        return Region(left, 0, self.legend_xy[0] - self.pad, self.height)

    def _legend(self, with_contact: bool):
        """The legend as an RGBA image and its top-left position (right edge, vertically centred)."""
        from PIL import Image, ImageDraw

        pad, small = self.pad, self.small_px
        bar_w = max(8, self.height // 40)
        bar_h = max(60, int(self.height * 0.40))
        values, labels = self.scale.ticks()
        swatches = [("head", HEAD_RGBA), ("tail", TAIL_RGBA)] + ([("touching", CONTACT_RGBA)] if with_contact else [])
        titles = ("speed /", "head speed")
        probe = ImageDraw.Draw(Image.new("RGBA", (1, 1)))
        text_w = max(probe.textlength(s, font=self.small) for s in [*labels, *titles, *(s for s, _ in swatches)])
        line_h = small + max(2, small // 5)
        w = int(max(bar_w + pad + text_w, text_w + bar_w + pad) + 3 * pad)
        h = int(2 * line_h + small // 2 + bar_h + small // 2 + pad + len(swatches) * line_h + 2 * pad)
        img = Image.new("RGBA", (w, h), (0, 0, 0, 160))
        draw = ImageDraw.Draw(img)
        y = pad
        for s in titles:
            draw.text((pad, y), s, font=self.small, fill=WHITE)
            y += line_h
        x0, y0 = pad, y + small // 2
        # The bar, top = fastest (u = 1), bottom = slowest (u = 0).
        u = np.linspace(1.0, 0.0, bar_h)
        ratio = self.scale.low + u * (self.scale.high - self.scale.low)
        rgb = (self.scale.colors(ratio)[:, :3] * 255).astype(np.uint8)
        column = np.repeat(rgb[:, None, :], bar_w, axis=1)
        img.paste(Image.fromarray(np.ascontiguousarray(column), "RGB"), (x0, y0))
        for value, label in zip(values, labels):
            ty = y0 + (1.0 - float(self.scale.unit(value))) * (bar_h - 1)
            draw.line([(x0 + bar_w, ty), (x0 + bar_w + pad, ty)], fill=WHITE, width=max(1, self.stroke))
            draw.text((x0 + bar_w + pad + 2, ty), label, font=self.small, fill=WHITE, anchor="lm")
        y = y0 + bar_h + small // 2 + pad
        for name, rgba in swatches:
            draw.rectangle([pad, y + 2, pad + bar_w, y + small - 1], fill=rgb255(rgba))
            draw.text((pad + bar_w + pad + 2, y), name, font=self.small, fill=WHITE)
            y += line_h
        return img, (self.width - w - pad, max(0, (self.height - h) // 2))

    def inset_box(self) -> tuple[int, int, int, int]:
        """The inset's pixels (left, top, right, bottom): the bottom-left corner."""
        s = self.inset_px
        return self.pad, self.height - s - self.pad, self.pad + s, self.height - self.pad

    def draw(self, pixels: np.ndarray, lines: Sequence[tuple[str, tuple[int, int, int]]],
             rings_px: np.ndarray | None = None, ring_radius_px: float = 0.0,
             labels: Sequence[tuple[str, np.ndarray, tuple[int, int, int]]] = (),
             inset: np.ndarray | None = None) -> np.ndarray:
        """The frame with ``lines`` (text, RGB) top left, the legend, rings round ``rings_px`` ((N, 2)),
        each label (text, (column, row), RGB) beside its point, and ``inset`` (a full frame from the zoom
        camera, its centre square shown) in the bottom-left corner."""
        from PIL import Image, ImageDraw

        img = Image.fromarray(pixels)
        draw = ImageDraw.Draw(img)
        stroke = self.stroke
        for text, (col, row), color in labels:
            if np.isfinite(col) and np.isfinite(row):  # beside its point, kept inside the frame
                x = min(max(col + self.small_px // 2, self.pad), self.width - draw.textlength(text, self.small) - self.pad)
                y = min(max(row - self.small_px // 2, self.small_px + self.pad), self.height - self.pad)
                draw.text((x, y), text, font=self.small, fill=color, stroke_width=stroke + 1, stroke_fill=(0, 0, 0),
                          anchor="ld")
        if rings_px is not None:
            r = max(ring_radius_px, self.small_px)
            for col, row in rings_px:
                if np.isfinite(col) and np.isfinite(row):
                    draw.ellipse([col - r, row - r, col + r, row + r], outline=CONTACT_TEXT_RGB, width=2 * stroke + 1)
        if inset is not None:
            self._paste_inset(img, draw, inset)
        img.paste(self.legend, self.legend_xy, self.legend)
        x, y = self.pad + self.font_px // 4, self.pad
        for text, color in lines:
            draw.text((x, y), text, font=self.font, fill=color, stroke_width=stroke, stroke_fill=(0, 0, 0))
            y += round(self.font_px * 1.25)
        return np.asarray(img)

    def _paste_inset(self, img, draw, frame: np.ndarray) -> None:
        from PIL import Image

        h, w = frame.shape[:2]
        side = min(h, w)
        top, left = (h - side) // 2, (w - side) // 2
        square = Image.fromarray(np.ascontiguousarray(frame[top:top + side, left:left + side]))
        box = self.inset_box()
        img.paste(square.resize((box[2] - box[0], box[3] - box[1]), Image.BILINEAR), box[:2])
        draw.rectangle(box, outline=CONTACT_TEXT_RGB, width=2 * self.stroke)
        draw.text((box[0] + self.pad, box[1] + self.pad // 2), f"contact, {INSET_SPAN_M:g} m across",
                  font=self.small, fill=WHITE, stroke_width=self.stroke, stroke_fill=(0, 0, 0))
