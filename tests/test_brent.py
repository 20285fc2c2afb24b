"""Brent's root of dragon_mj.proofs.numerics against SciPy's brentq: the same iterates, so the same digits."""

import math

import pytest

scipy_optimize = pytest.importorskip("scipy.optimize")

from dragon_mj.proofs.certify import ScanError
from dragon_mj.proofs import numerics
from dragon_mj.proofs.numerics import BRENT_RTOL, brent_root

CASES = [
    (lambda x: x ** 3 - 2 * x - 5, 2.0, 3.0),
    (lambda x: math.cos(x) - x, 0.0, 1.0),
    (lambda x: math.exp(x) - 1e3, 0.0, 20.0),
    (lambda x: (x - 0.3) ** 7, -1.0, 2.0),           # flat root: bisection steps
    (lambda x: math.atan(50 * (x - 0.123456789)), -3.0, 4.0),
    (lambda x: 1e-12 * (x - 7.5), 7.0, 9.0),
    (lambda x: math.sin(x), 3.0, 3.5),
]


@pytest.mark.parametrize("tol", [1e-10, 1e-6, 1e-2])
@pytest.mark.parametrize("case", range(len(CASES)))
def test_same_root_and_same_calls_as_scipy(case, tol):
    f, a, b = CASES[case]
    ours_calls, theirs_calls = [], []
    ours = brent_root(lambda x: ours_calls.append(x) or f(x), a, b, f(a), f(b), tol)
    theirs = scipy_optimize.brentq(lambda x: theirs_calls.append(x) or f(x), a, b, xtol=tol, rtol=BRENT_RTOL,
                                   maxiter=200)
    assert ours == theirs
    # SciPy evaluates both ends first; ours is handed their values.
    assert ours_calls == theirs_calls[2:]
    assert abs(f(ours)) <= abs(f(ours + 2 * tol)) or abs(f(ours)) <= abs(f(ours - 2 * tol))


def test_reversed_bracket_and_exact_ends():
    f = lambda x: x - 0.25  # noqa: E731
    assert brent_root(f, 1.0, 0.0, f(1.0), f(0.0), 1e-12) == pytest.approx(0.25, abs=1e-12)
    assert brent_root(f, 0.25, 1.0, 0.0, f(1.0), 1e-12) == 0.25
    assert brent_root(f, 0.0, 0.25, f(0.0), 0.0, 1e-12) == 0.25


def test_a_jump_is_bracketed_and_too_few_steps_is_an_error(monkeypatch):
    # A jump with no root: the bracket shrinks onto it, within tol, never a hang.
    f = lambda x: -1.0 if x < 0.5 else 1.0  # noqa: E731
    assert abs(brent_root(f, 0.0, 1.0, -1.0, 1.0, 1e-9) - 0.5) < 1e-8
    monkeypatch.setattr(numerics, "MAX_BRENT", 5)
    with pytest.raises(ScanError, match="did not converge"):
        numerics.brent_root(f, 0.0, 1.0, -1.0, 1.0, 1e-9)
