"""The figures' look: the Agg canvas, the fonts (a CJK one for Chinese labels), and writing PNG and SVG.

Each figure gets its own Agg canvas (matplotlib's object API, no pyplot), so
nothing global changes: a notebook keeps its own backend.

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
import matplotlib.font_manager as font_manager
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dragon_mj.errors import DragonError
from dragon_mj.outputs.files import atomic_path

PNG_DPI = 150
# zlib level of the PNGs: 1 encodes several times faster than the default 6, files about a third larger.
PNG_COMPRESSION = 1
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
    # (A fixed title height spares matplotlib a search of every tick label at each draw.)
    rc = {"font.size": 9, "axes.titlesize": 10, "axes.titley": 1.0, "axes.titlepad": 5.0, "axes.grid": True,
          "grid.alpha": 0.3, "svg.fonttype": "path"}
    if lang == "zh":
        rc.update({"font.family": [cjk_font_family(), "DejaVu Sans"], "axes.unicode_minus": False})
    with matplotlib.rc_context(rc):
        yield


def new_figure(width_in: float, height_in: float, margins: tuple[float, float, float, float],
               wspace: float = 0.2, hspace: float = 0.2) -> Figure:
    """A figure on its own Agg canvas (no pyplot: nothing global is kept), its subplots within ``margins``.

    Args:
      width_in, height_in: size (inches).
      margins: (left, right, bottom, top) of the subplot area, as fractions of the figure.
      wspace, hspace: gaps between subplots, as fractions of their mean width and height.

    The layout is fixed rather than computed (matplotlib's constrained layout
    doubles the time to write a figure).
    """
    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasAgg(fig)
    left, right, bottom, top = margins
    fig.subplots_adjust(left=left, right=right, bottom=bottom, top=top, wspace=wspace, hspace=hspace)
    return fig


def figure_files(stem: Path) -> list[Path]:
    """The files a figure is written as: ``stem.png`` and ``stem.svg``."""
    return [Path(stem).with_suffix(".png"), Path(stem).with_suffix(".svg")]


def save(fig: Figure, stem: Path) -> list[Path]:
    """Write ``fig`` as :func:`figure_files` (the PNG at :data:`PNG_DPI`), each atomically; return their paths."""
    written = []
    for path in figure_files(stem):
        options = {"dpi": PNG_DPI, "pil_kwargs": {"compress_level": PNG_COMPRESSION}} if path.suffix == ".png" else {}
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix[1:], **options)
        written.append(path)
    return written
