"""Root finding and maximisation for the searches: Brent's root and a vectorized golden section; rounding a
bench count up to a step."""

from __future__ import annotations

import math

import numpy as np

from dragon_mj.proofs.certify import ScanError

_INVPHI = (math.sqrt(5.0) - 1.0) / 2.0
# Golden-section iterations at most (each shrinks the brackets by 0.618).
MAX_GOLDEN = 200
# Brent's method: iterations at most, and its relative tolerance (four machine epsilons).
MAX_BRENT = 200
BRENT_RTOL = 4 * float(np.finfo(float).eps)


def round_up(count, step: int):
    """``count`` (an int or an int array) rounded up to a multiple of ``step``."""
    return -(-count // step) * step


def brent_root(f, a: float, b: float, fa: float, fb: float, tol: float) -> float:
    """Root of ``f`` in [a, b], where f(a) and f(b) (given, not re-evaluated) have opposite signs, to ``tol``.

    Brent's method with inverse quadratic interpolation, step for step as
    SciPy's ``brentq`` (same iterates, same digits: tests compare them), here
    so that the searches need no SciPy import (about 0.5 s a process).

    Raises:
      ScanError: when it has not converged after ``MAX_BRENT`` evaluations.
    """
    if fa == 0:
        return a
    if fb == 0:
        return b
    x_pre, x_cur, f_pre, f_cur = float(a), float(b), float(fa), float(fb)
    x_blk = f_blk = s_pre = s_cur = 0.0
    for _ in range(MAX_BRENT):
        if f_pre != 0 and f_cur != 0 and math.copysign(1.0, f_pre) != math.copysign(1.0, f_cur):
            # The bracket is [x_pre, x_cur]: x_blk keeps its other end.
            x_blk, f_blk = x_pre, f_pre
            s_pre = s_cur = x_cur - x_pre
        if abs(f_blk) < abs(f_cur):
            x_pre, x_cur, x_blk = x_cur, x_blk, x_cur
            f_pre, f_cur, f_blk = f_cur, f_blk, f_cur
        delta = (tol + BRENT_RTOL * abs(x_cur)) / 2
        s_bis = (x_blk - x_cur) / 2
        if f_cur == 0 or abs(s_bis) < delta:
            return x_cur
        if abs(s_pre) > delta and abs(f_cur) < abs(f_pre):
            if x_pre == x_blk:      # secant
                s_try = -f_cur * (x_cur - x_pre) / (f_cur - f_pre)
            else:                   # inverse quadratic interpolation
                d_pre = (f_pre - f_cur) / (x_pre - x_cur)
                d_blk = (f_blk - f_cur) / (x_blk - x_cur)
                s_try = -f_cur * (f_blk * d_blk - f_pre * d_pre) / (d_blk * d_pre * (f_blk - f_pre))
            if 2 * abs(s_try) < min(abs(s_pre), 3 * abs(s_bis) - delta):
                s_pre, s_cur = s_cur, s_try
            else:
                s_pre = s_cur = s_bis
        else:
            s_pre = s_cur = s_bis
        x_pre, f_pre = x_cur, f_cur
        x_cur += s_cur if abs(s_cur) > delta else (delta if s_bis > 0 else -delta)
        f_cur = float(f(x_cur))
    raise ScanError(f"Brent's method did not converge in {MAX_BRENT} steps on [{a}, {b}]")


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
