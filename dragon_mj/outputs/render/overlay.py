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

from dragon_mj.outputs.render.cameras import Region
from dragon_mj.outputs.render.colors import CONTACT_RGBA, CONTACT_TEXT_RGB, HEAD_RGBA, TAIL_RGBA, SpeedScale, rgb255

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
        right = self.legend_xy[0] - self.pad
        if right - left < 0.4 * self.width:  # a thumbnail: the legend covers what it must, the dragon is whole
            return Region(0, 0, self.width, self.height)
        return Region(left, 0, right, self.height)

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
        img = Image.new("RGBA", (w, h), (16, 17, 20, 255))  # opaque: no bench shows through it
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
        camera, its centre square shown) in the bottom-left corner.

        Draws into ``pixels`` (and returns it), through Pillow on the small boxes that change only: a whole
        1280x720 frame through Pillow and back costs more than all the drawing.
        """
        frame = pixels if pixels.flags.writeable else pixels.copy()
        stroke = self.stroke
        for text, (col, row), color in labels:
            if np.isfinite(col) and np.isfinite(row):  # beside its point, kept inside the frame
                w = self.small.getlength(text) + 2 * stroke + 2
                x = min(max(col + self.small_px // 2, self.pad), self.width - w - self.pad)
                y = min(max(row - self.small_px // 2, self.small_px + self.pad), self.height - self.pad)
                box = (x - stroke - 1, y - self.small_px - 2 * stroke - 2, x + w, y + 2 * stroke + 2)
                self._on(frame, box, lambda d, ox, oy, x=x, y=y, text=text, color=color: self._text(
                    d, (x - ox, y - oy), text, self.small, color, anchor="ld"))
        if rings_px is not None:
            r = max(ring_radius_px, self.small_px)
            for col, row in rings_px:
                if np.isfinite(col) and np.isfinite(row):
                    self._on(frame, (col - r - 1, row - r - 1, col + r + 2, row + r + 2),
                             lambda d, ox, oy, col=col, row=row: d.ellipse(
                                 [col - r - ox, row - r - oy, col + r - ox, row + r - oy],
                                 outline=CONTACT_TEXT_RGB, width=2 * stroke + 1))
        if inset is not None:
            self._paste_inset(frame, inset)
        self._blend_legend(frame)
        if lines:
            line_h = round(self.font_px * 1.25)
            x0, y0 = self.pad + self.font_px // 4, self.pad
            w = max(self.font.getlength(text) for text, _ in lines) + 2 * stroke + 2
            box = (x0 - stroke - 1, y0 - stroke - 1, x0 + w, y0 + line_h * len(lines) + self.font_px // 2)

            def caption(d, ox, oy):
                for k, (text, color) in enumerate(lines):
                    self._text(d, (x0 - ox, y0 + k * line_h - oy), text, self.font, color)
            self._on(frame, box, caption)
        return frame

    def _text(self, draw, xy, text: str, font, color, anchor: str = "la") -> None:
        """Text with a black drop shadow (readable on the floor and on the benches; a stroke costs 5x more)."""
        d = self.stroke + 1
        for dx, dy in ((d, d), (-1, -1)):
            draw.text((xy[0] + dx, xy[1] + dy), text, font=font, fill=(0, 0, 0), anchor=anchor)
        draw.text(xy, text, font=font, fill=color, anchor=anchor)

    def _on(self, frame: np.ndarray, box, paint) -> None:
        """Run ``paint(draw, left, top)`` on the part of ``frame`` inside ``box`` (pixels, clipped to the frame)."""
        from PIL import Image, ImageDraw

        left, top = max(0, int(box[0])), max(0, int(box[1]))
        right, bottom = min(self.width, int(np.ceil(box[2]))), min(self.height, int(np.ceil(box[3])))
        if right <= left or bottom <= top:
            return
        img = Image.fromarray(frame[top:bottom, left:right])
        paint(ImageDraw.Draw(img), left, top)
        frame[top:bottom, left:right] = np.asarray(img)

    def _blend_legend(self, frame: np.ndarray) -> None:
        """Alpha-blend the legend (RGBA) into the frame at its place (copy it, where it is opaque throughout:
        the same pixels, at a tenth of the cost)."""
        if not hasattr(self, "_legend_premultiplied"):  # integer blend: a float one costs ten times more
            rgba = np.asarray(self.legend, dtype=np.uint16)
            self._legend_premultiplied = rgba[..., :3] * rgba[..., 3:] + 127
            self._legend_keep = 255 - rgba[..., 3:]
            self._legend_rgb = rgba[..., :3].astype(np.uint8) if not self._legend_keep.any() else None
        x, y = max(0, self.legend_xy[0]), self.legend_xy[1]
        part = frame[y:y + self._legend_keep.shape[0], x:x + self._legend_keep.shape[1]]  # cut to a tiny frame
        h, w = part.shape[:2]
        if self._legend_rgb is not None:
            part[:] = self._legend_rgb[:h, :w]
            return
        part[:] = ((part * self._legend_keep[:h, :w] + self._legend_premultiplied[:h, :w]) // 255).astype(np.uint8)

    def _paste_inset(self, frame: np.ndarray, zoomed: np.ndarray) -> None:
        from PIL import Image

        h, w = zoomed.shape[:2]
        side = min(h, w)
        top, left = (h - side) // 2, (w - side) // 2
        square = Image.fromarray(np.ascontiguousarray(zoomed[top:top + side, left:left + side]))
        box = self.inset_box()
        frame[box[1]:box[3], box[0]:box[2]] = np.asarray(square.resize((box[2] - box[0], box[3] - box[1]),
                                                                       Image.BILINEAR))

        def border(d, ox, oy):
            d.rectangle((box[0] - ox, box[1] - oy, box[2] - ox - 1, box[3] - oy - 1), outline=CONTACT_TEXT_RGB,
                        width=2 * self.stroke)
            self._text(d, (box[0] + self.pad - ox, box[1] + self.pad // 2 - oy), f"contact ({INSET_SPAN_M:g} m)",
                       self.small, WHITE)
        self._on(frame, box, border)
