"""A package's top level that imports its modules only when one of its names is first asked for (PEP 562).

So ``python -m dragon_mj.render`` (or ``dragon_mj.sweep``) sets its signal lines (:mod:`dragon_mj.startup`)
before the package's modules import numpy, Pillow or pandas.
"""

from __future__ import annotations

import importlib
from typing import Callable


def lazy_exports(package: str, exports: dict[str, str], namespace: dict) -> tuple[Callable, Callable]:
    """The ``__getattr__`` and ``__dir__`` of ``package``, whose names ``exports`` maps to the submodule each
    comes from; ``namespace`` is the package's ``globals()`` (a name, once imported, is kept there)."""

    def __getattr__(name: str):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f".{exports[name]}", package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(exports))

    return __getattr__, __dir__
