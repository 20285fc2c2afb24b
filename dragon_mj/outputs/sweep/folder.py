"""A sweep's output folder owns only what a sweep wrote there: ``DIR/.sweep.json`` records each file.

Before any work, :func:`check_folder` refuses a folder holding anything a sweep did not write (a user's own
``sweep.csv`` or ``figures/mine.png``, a file a sweep wrote that was edited since); ``parts/`` is always the
sweep's. After the tables and figures are written, :func:`record` lists them and removes the figures of an
earlier grid that this one did not draw again.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from dragon_mj.errors import DragonError
from dragon_mj.outputs.files import write_text_atomic

RECORD = ".sweep.json"
PARTS = "parts"


class SweepFolderError(DragonError, OSError):
    """The output folder holds files that no sweep wrote."""


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _recorded(out: Path) -> dict[str, str]:
    """The files the last sweep into ``out`` wrote, ``{relative path: sha256}`` (empty if none is recorded)."""
    try:
        files = json.loads((out / RECORD).read_text(encoding="utf-8"))["files"]
    except (OSError, ValueError, KeyError, TypeError):
        return {}
    return {str(k): str(v) for k, v in files.items()} if isinstance(files, dict) else {}


def _entries(out: Path) -> list[str]:
    """Every file under ``out`` but the record and ``parts/``, as paths relative to ``out``."""
    found = []
    for root, dirs, files in os.walk(out):
        rel = Path(root).relative_to(out)
        if rel == Path("."):
            dirs[:] = [d for d in dirs if d != PARTS]
        found += [str(rel / f) if rel != Path(".") else f for f in files if not (rel == Path(".") and f == RECORD)]
    return sorted(found)


def check_folder(out: Path) -> None:
    """Raise :class:`SweepFolderError` if ``out`` holds a file no sweep wrote, or one changed since."""
    if not out.is_dir():
        return
    recorded = _recorded(out)
    foreign = [name for name in _entries(out)
               if name not in recorded or (out / name).is_symlink() or _digest(out / name) != recorded[name]]
    if foreign:
        shown = ", ".join(foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3 else "")
        raise SweepFolderError(f"{out} holds files that no sweep wrote ({shown}); give a new folder, "
                               "or move them away")


def record(out: Path, written: list[Path]) -> None:
    """Record ``written`` (files under ``out``) as this sweep's, and remove what an earlier sweep recorded that
    this one did not write again (an earlier grid's figures)."""
    names = {str(Path(p).relative_to(out)): _digest(Path(p)) for p in written}
    for stale in set(_recorded(out)) - set(names):
        path = out / stale
        if path.is_file() and not path.is_symlink():
            path.unlink()
    write_text_atomic(out / RECORD, json.dumps({"files": names}, indent=2, sort_keys=True) + "\n")
