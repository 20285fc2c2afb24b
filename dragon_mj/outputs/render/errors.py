"""The render's bad-input error (the GL and encoder failures live with their modules)."""

from __future__ import annotations

from dragon_mj.errors import DragonError


class RenderError(DragonError, ValueError):
    """Bad input to a render (a flag, a file, a time range); the message says which and how to fix it."""
