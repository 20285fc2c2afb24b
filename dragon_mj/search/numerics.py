"""Root finding and maximisation for the searches: Brent's root (SciPy's) and a vectorized golden section."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

_INVPHI = (math.sqrt(5.0) - 1.0) / 2.0
# Golden-section iterations at most (each shrinks the brackets by 0.618).
MAX_GOLDEN = 200


def brent_root(f, a: float, b: float, fa: float, fb: float, tol: float) -> float:
    """Root of ``f`` in [a, b], where f(a) and f(b) (given, not re-evaluated) have opposite signs, to ``tol``.

    SciPy's Brent method (:func:`scipy.optimize.brentq`); the values at the
    ends are handed in so that an expensive ``f`` is not called twice there.
    """
    if fa == 0:
        return a
    if fb == 0:
        return b

    def known(x: float) -> float:
        return fa if x == a else fb if x == b else f(x)

    return float(brentq(known, a, b, xtol=tol, rtol=4 * np.finfo(float).eps, maxiter=200))


def golden_max(f, lo: np.ndarray, hi: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Maximise ``f`` (vector to vector) on each bracket [lo, hi] by golden sections, all at once.

    Kept rather than SciPy's ``elementwise.find_minimum``: that needs a
    bracketing triple per bracket and settles each bracket separately, while
    here one call of ``f`` (one chain solve) serves every bracket of a step.

    Returns the best abscissae and values found.
    """
    a, b = lo.astype(float).copy(), hi.astype(float).copy()
    c, d = b - _INVPHI * (b - a), a + _INVPHI * (b - a)
    fc, fd = f(np.concatenate((c, d))).reshape(2, -1)
    best_x, best_f = np.where(fc >= fd, c, d), np.maximum(fc, fd)
    for _ in range(MAX_GOLDEN):
        if np.max(b - a) <= tol:
            break
        left = fc >= fd  # the maximum lies in [a, d]
        a, b = np.where(left, a, c), np.where(left, d, b)
        c_new = np.where(left, b - _INVPHI * (b - a), d)
        d_new = np.where(left, c, a + _INVPHI * (b - a))
        x = np.where(left, c_new, d_new)
        fx = f(x)
        fc, fd = np.where(left, fx, fd), np.where(left, fc, fx)
        c, d = c_new, d_new
        better = fx > best_f
        best_x, best_f = np.where(better, x, best_x), np.where(better, fx, best_f)
    return best_x, best_f
