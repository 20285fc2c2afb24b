"""The figures' look: the Agg canvas, the fonts (a CJK one for Chinese labels), and writing PNG and SVG.

Chinese labels need a CJK font. Debian's ``fonts-noto-cjk`` (installed by
``scripts/install-system-deps.sh``) is registered with matplotlib's font
manager by its file path, so no matplotlib configuration is needed.
"""

from __future__ import annotations

import contextlib
import functools
from pathlib import Path
from typing import Iterator

import matplotlib

matplotlib.use("Agg")  # no display; the figures are only written to files or returned
import matplotlib.font_manager as font_manager  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..errors import DragonError  # noqa: E402
from ..files import atomic_path  # noqa: E402

PNG_DPI = 150
# zlib level of the PNGs: 3 encodes about twice as fast as the default 6, files about 10 % larger.
PNG_COMPRESSION = 3
# Where Debian's fonts-noto-cjk puts Noto Sans CJK (the first one found is used).
CJK_FONT_FILES = (
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/truetype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/opentype/noto/NotoSerifCJK-Regular.ttc",
)


class FontMissing(DragonError, RuntimeError):
    """No CJK font for Chinese labels; the message says what to install."""


@functools.cache
def cjk_font_family() -> str:
    """Register Noto Sans CJK with matplotlib (by file path) and return its family name.

    Raises:
      FontMissing: when none of :data:`CJK_FONT_FILES` exists.
    """
    for path in CJK_FONT_FILES:
        if Path(path).is_file():
            font_manager.fontManager.addfont(path)
            return font_manager.FontProperties(fname=path).get_name()
    raise FontMissing("--lang zh needs a CJK font (Noto Sans CJK, Debian's fonts-noto-cjk): "
                      "run scripts/install-system-deps.sh, or use --lang en")


@contextlib.contextmanager
def language(lang: str) -> Iterator[None]:
    """Matplotlib settings for figures made inside the block: fonts for ``lang`` and the house style."""
    rc = {"font.size": 9, "axes.titlesize": 10, "axes.grid": True, "grid.alpha": 0.3, "svg.fonttype": "path"}
    if lang == "zh":
        rc.update({"font.family": [cjk_font_family(), "DejaVu Sans"], "axes.unicode_minus": False})
    with matplotlib.rc_context(rc):
        yield


def new_figure(width_in: float, height_in: float) -> Figure:
    """A figure on the Agg canvas, laid out by matplotlib's constrained layout (no pyplot: nothing global is kept)."""
    return Figure(figsize=(width_in, height_in), layout="constrained")


def save(fig: Figure, stem: Path) -> list[Path]:
    """Write ``fig`` as ``stem.png`` (at :data:`PNG_DPI`) and ``stem.svg``, each atomically; return both paths."""
    if fig.get_layout_engine() is not None and fig.get_layout_engine().adjust_compatible:
        # Lay the figure out once and keep the positions: both formats then skip the layout pass.
        fig.draw_without_rendering()
        fig.set_layout_engine("none")
    written = []
    for suffix, options in ((".png", {"dpi": PNG_DPI, "pil_kwargs": {"compress_level": PNG_COMPRESSION}}),
                            (".svg", {})):
        path = stem.with_suffix(suffix)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=suffix[1:], **options)
        written.append(path)
    return written
