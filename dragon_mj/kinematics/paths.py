"""Exact planar paths the dragon walks: the path interface, circular arcs and the composite turn-around path.

Every path is walked towards increasing arc length ``s`` (metres). Each path
also has a parameter ``u`` that increases with ``s`` and in which its points
are closed-form (radians for a spiral, metres for an arc); the chain solver
works in ``u`` so that it never inverts an arc length per handle. The spiral
is :mod:`.spiral`, a path in a rescaled parameter :mod:`.scaled_path`.

All functions take numpy arrays of any shape; points have a trailing axis 2.
"""

from __future__ import annotations

import abc

import numpy as np

# x (x^2 + 4) / (x^2 + 1)^3 is largest at x = sqrt((sqrt(337) - 17) / 6) = 0.47567 (a root of
# 3 x^4 + 17 x^2 - 4); the maximum is flat, so rounding it moves the value by about 1e-32.
_RATE_PEAK = float(np.sqrt((np.sqrt(337.0) - 17.0) / 6.0))


class Path(abc.ABC):
    """A planar curve walked towards increasing arc length ``s`` (m)."""

    @abc.abstractmethod
    def point_at(self, u: np.ndarray) -> np.ndarray:
        """Point (m) at parameter ``u``; shape ``u.shape + (2,)``."""

    @abc.abstractmethod
    def velocity_at(self, u: np.ndarray) -> np.ndarray:
        """Derivative dP/du at parameter ``u``; shape ``u.shape + (2,)``."""

    @abc.abstractmethod
    def arclength(self, u: np.ndarray) -> np.ndarray:
        """Arc length ``s`` (m) at parameter ``u``."""

    @abc.abstractmethod
    def param(self, s: np.ndarray) -> np.ndarray:
        """Parameter ``u`` at arc length ``s`` (m); the inverse of :meth:`arclength`."""

    def frame_at(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Point and dP/du at ``u`` as four arrays (x, y, dx/du, dy/du): the chain solver's hot path."""
        p, v = self.point_at(u), self.velocity_at(u)
        return p[..., 0], p[..., 1], v[..., 0], v[..., 1]

    def polar_form(self) -> tuple[float, float, float, float, float, float] | None:
        """Coefficients (cx, cy, rho0, rho1, phi0, phi1) with which, for every ``u``,
        P(u) = (cx, cy) + rho (cos phi, sin phi), rho = rho0 + rho1 u (m), phi = phi0 + phi1 u (rad);
        None when the path has no such form. Lets :class:`CompositePath` evaluate all its
        pieces with one vectorized formula."""
        return None

    def point(self, s: np.ndarray) -> np.ndarray:
        """Point (m) at arc length ``s`` (m)."""
        return self.point_at(self.param(np.asarray(s, dtype=float)))

    def tangent(self, s: np.ndarray) -> np.ndarray:
        """Unit tangent, in the walking direction, at arc length ``s`` (m)."""
        return unit(self.velocity_at(self.param(np.asarray(s, dtype=float))))


def unit(v: np.ndarray) -> np.ndarray:
    """``v`` divided by its length along the last axis."""
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


class CircularArc(Path):
    """A circular arc walked at unit speed in ``u``: u = s (m).

    Args:
      center: centre (m).
      radius_m: radius (m), > 0.
      start_angle_rad: polar angle, about the centre, of the point at s = 0.
      turn: +1 walked counter-clockwise, -1 clockwise.
    """

    def __init__(self, center, radius_m: float, start_angle_rad: float, turn: float):
        if not radius_m > 0:
            raise ValueError(f"arc radius must be positive, got {radius_m}")
        self.center = np.asarray(center, dtype=float)
        self.radius_m = float(radius_m)
        self.start_angle_rad = float(start_angle_rad)
        self.turn = float(np.sign(turn))

    def angle(self, u):
        """Polar angle about the centre (radians) at parameter ``u``."""
        return self.start_angle_rad + self.turn * np.asarray(u, dtype=float) / self.radius_m

    def point_at(self, u):
        a = self.angle(u)
        return self.center + self.radius_m * np.stack((np.cos(a), np.sin(a)), axis=-1)

    def velocity_at(self, u):
        a = self.angle(u)
        return self.turn * np.stack((-np.sin(a), np.cos(a)), axis=-1)

    def polar_form(self):
        """rho = radius, phi = start angle + turn u / radius."""
        return (float(self.center[0]), float(self.center[1]), self.radius_m, 0.0, self.start_angle_rad,
                self.turn / self.radius_m)

    def arclength(self, u):
        return np.asarray(u, dtype=float)

    def param(self, s):
        return np.asarray(s, dtype=float)


class CompositePath(Path):
    """Pieces joined end to end at joints; the first piece extends backward and
    the last forward without end.

    Global ``u`` and ``s`` are both 0 at the first joint (the end of piece 0)
    and grow along the path; inside piece k, u_global = U_k + (u_local - a_k)
    and s_global = S_k + (s_local(u_local) - s_local(a_k)), where a_k is the
    piece's local parameter at its reference joint (its start; for piece 0 its
    end) and U_k, S_k are that joint's global parameter and arc length.

    Args:
      pieces: the paths, in walking order.
      joints_u: for each joint between piece k and k+1, the pair
        (local u where piece k ends, local u where piece k+1 starts).
    """

    def __init__(self, pieces: list[Path], joints_u: list[tuple[float, float]]):
        if len(joints_u) != len(pieces) - 1 or not pieces:
            raise ValueError("need one joint between every two consecutive pieces")
        self.pieces = pieces
        ref = [joints_u[0][0]] + [start for _, start in joints_u]
        ends = [end for end, _ in joints_u]
        ref_u, ref_s = [0.0, 0.0], [0.0, 0.0]
        for k in range(1, len(pieces) - 1):
            ref_u.append(ref_u[-1] + ends[k] - ref[k])
            ref_s.append(ref_s[-1] + self._local_s(pieces[k], ends[k]) - self._local_s(pieces[k], ref[k]))
        self.ref_local_u = np.asarray(ref, dtype=float)
        self.ref_local_s = np.array([self._local_s(p, a) for p, a in zip(pieces, ref)])
        self.ref_u = np.asarray(ref_u[: len(pieces)], dtype=float)
        self.ref_s = np.asarray(ref_s[: len(pieces)], dtype=float)
        self.joint_u = self.ref_u[1:]
        self.joint_s = self.ref_s[1:]
        self._polar = self._polar_table()

    def _polar_table(self) -> np.ndarray | None:
        """Each piece's :meth:`Path.polar_form` in the global parameter, shape (6, pieces), or None.

        Inside piece k, local u = global u + (a_k - U_k), folded into rho0 and phi0.
        """
        forms = [piece.polar_form() for piece in self.pieces]
        if any(form is None for form in forms):
            return None
        table = np.array(forms, dtype=float).T
        offset = self.ref_local_u - self.ref_u
        table[2] += table[3] * offset
        table[4] += table[5] * offset
        return table

    def _polar_frame(self, u: np.ndarray):
        """(x, y, dx/du, dy/du) of every piece by one formula: P = C + rho (cos phi, sin phi)."""
        cx, cy, r0, r1, p0, p1 = self._polar.take(self.joint_u.searchsorted(u, side="right"), axis=1)
        rho = r0 + r1 * u
        phi = p0 + p1 * u
        c, s = np.cos(phi), np.sin(phi)
        w = rho * p1
        return cx + rho * c, cy + rho * s, r1 * c - w * s, r1 * s + w * c

    @staticmethod
    def _local_s(piece: Path, u: float) -> float:
        return float(piece.arclength(np.array(u, dtype=float)))

    def piece_index(self, u: np.ndarray) -> np.ndarray:
        """Index of the piece that holds global parameter ``u``."""
        return np.searchsorted(self.joint_u, u, side="right")

    def _dispatch(self, u, method: str):
        u = np.asarray(u, dtype=float)
        which = self.piece_index(u)
        out = np.empty(u.shape + ((2,) if method != "arclength" else ()), dtype=float)
        for k, piece in enumerate(self.pieces):
            mask = which == k
            if np.any(mask):
                value = getattr(piece, method)(self.ref_local_u[k] + (u[mask] - self.ref_u[k]))
                if method == "arclength":
                    value = self.ref_s[k] + (value - self.ref_local_s[k])
                out[mask] = value
        return out

    def point_at(self, u):
        if self._polar is None:
            return self._dispatch(u, "point_at")
        x, y, _, _ = self._polar_frame(np.asarray(u, dtype=float))
        return np.stack((x, y), axis=-1)

    def frame_at(self, u):
        if self._polar is None:
            p, v = self._dispatch(u, "point_at"), self._dispatch(u, "velocity_at")
            return p[..., 0], p[..., 1], v[..., 0], v[..., 1]
        return self._polar_frame(np.asarray(u, dtype=float))

    def velocity_at(self, u):
        if self._polar is None:
            return self._dispatch(u, "velocity_at")
        _, _, dx, dy = self._polar_frame(np.asarray(u, dtype=float))
        return np.stack((dx, dy), axis=-1)

    def arclength(self, u):
        return self._dispatch(u, "arclength")

    def tangent_angle(self, u) -> np.ndarray:
        """Direction of the walking tangent at ``u`` (rad), continuous along the whole path.

        From the polar form: dP/du = rho1 e_rho + rho phi1 e_phi, so the angle
        is phi + atan2(rho phi1, rho1); inside a piece neither argument changes
        sign, and the pieces are offset by whole turns to join continuously.
        Within each piece it is monotone (arcs and spirals have no inflection),
        so its range over an interval is reached at the ends and the joints.
        """
        if self._polar is None:
            raise NotImplementedError("tangent_angle needs every piece in polar form")
        u = np.asarray(u, dtype=float)
        which = self.joint_u.searchsorted(u, side="right")
        return self._piece_tangent_angle(u, which) + self._angle_offsets()[which]

    def _piece_tangent_angle(self, u: np.ndarray, which: np.ndarray) -> np.ndarray:
        _, _, r0, r1, p0, p1 = self._polar.take(which, axis=1)
        return p0 + p1 * u + np.arctan2((r0 + r1 * u) * p1, r1)

    def _angle_offsets(self) -> np.ndarray:
        """Whole turns (rad) added to each piece's tangent angle so it joins the piece before."""
        if getattr(self, "_offsets", None) is None:
            offsets = [0.0]
            for k, u in enumerate(self.joint_u):
                before = float(self._piece_tangent_angle(np.array(u), np.array(k))) + offsets[-1]
                after = float(self._piece_tangent_angle(np.array(u), np.array(k + 1)))
                offsets.append(2.0 * np.pi * round((before - after) / (2.0 * np.pi)))
            self._offsets = np.array(offsets)
        return self._offsets

    def max_curvature_per_m(self) -> float:
        """The largest curvature of the path (1/m); inf where a piece reaches its centre.

        In polar form rho(phi) with rho' = d rho / d phi constant, the curvature
        is (rho^2 + 2 rho'^2) / (rho^2 + rho'^2)^1.5, which falls as rho grows;
        so each piece's largest is at its smallest rho, an end of its stretch.
        """
        if getattr(self, "_max_curvature", None) is None:
            if self._polar is None:
                raise NotImplementedError("max_curvature_per_m needs every piece in polar form")
            ends = np.concatenate(([-np.inf], self.joint_u, [np.inf]))
            best = 0.0
            for k in range(len(self.pieces)):
                _, _, r0, r1, _, p1 = self._polar[:, k]
                lo, hi = ends[k], ends[k + 1]
                u = lo if r1 > 0 else hi            # where rho is smallest on the stretch
                if not np.isfinite(u):
                    if r1 != 0:
                        return float("inf")
                    u = 0.0
                rho = r0 + r1 * u
                if not rho > 0:
                    return float("inf")
                slope = r1 / p1
                best = max(best, (rho * rho + 2 * slope * slope) / (rho * rho + slope * slope) ** 1.5)
            self._max_curvature = float(best)
        return self._max_curvature

    def curvature_bounds(self, u_lo: np.ndarray, u_hi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Smallest and largest signed curvature (1/m) and largest |d kappa / ds| (1/m^2) over each
        stretch [u_lo, u_hi] of the path (positive: turning counter-clockwise).

        In polar form with a = d rho / d phi constant, the curvature is
        sign(phi1) (rho^2 + 2 a^2) / (rho^2 + a^2)^1.5, monotone in rho, and rho is
        monotone in u on a piece: so its extremes over a stretch are at the
        stretch's ends and at both sides of every joint inside. Its rate along
        the path is |a| rho (rho^2 + 4 a^2) / (rho^2 + a^2)^3 (0 on an arc), which
        rises up to rho = ``_RATE_PEAK`` |a| and falls beyond: on a piece's part
        of the stretch it is at most its value at the larger of that rho and
        the part's smaller end.
        """
        if self._polar is None:
            raise NotImplementedError("curvature_bounds needs every piece in polar form")
        u_lo, u_hi = np.broadcast_arrays(np.asarray(u_lo, dtype=float), np.asarray(u_hi, dtype=float))
        points = [(u_lo, self.joint_u.searchsorted(u_lo, side="right")),
                  (u_hi, self.joint_u.searchsorted(u_hi, side="left"))]
        for k, u in enumerate(self.joint_u):
            inside = (u_lo < u) & (u < u_hi)
            if np.any(inside):
                at = np.where(inside, u, u_lo)
                points += [(at, np.where(inside, k, points[0][1])), (at, np.where(inside, k + 1, points[0][1]))]
        kappa = [self._curvature(u, piece) for u, piece in points]
        rate = [self._curvature_rate_bound(u, piece) for u, piece in points]
        return np.min(kappa, axis=0), np.max(kappa, axis=0), np.max(rate, axis=0)

    def curvature(self, u: np.ndarray) -> np.ndarray:
        """Signed curvature (1/m) at ``u`` (positive: turning counter-clockwise); at a joint, the next piece's."""
        u = np.asarray(u, dtype=float)
        return self._curvature(u, self.joint_u.searchsorted(u, side="right"))

    def _curvature(self, u: np.ndarray, piece: np.ndarray) -> np.ndarray:
        """Signed curvature (1/m) at ``u`` on ``piece``."""
        _, _, r0, r1, _, p1 = self._polar.take(piece, axis=1)
        rho = r0 + r1 * u
        a2 = (r1 / p1) ** 2
        q = rho * rho + a2
        return np.sign(p1) * (rho * rho + 2.0 * a2) / (q * np.sqrt(q))

    def _curvature_rate_bound(self, u: np.ndarray, piece: np.ndarray) -> np.ndarray:
        """The bound of |d kappa / ds| (1/m^2) of :meth:`curvature_bounds` for a part of ``piece`` whose
        smaller rho is the one at ``u``."""
        _, _, r0, r1, _, p1 = self._polar.take(piece, axis=1)
        a = np.abs(r1 / p1)
        top = np.maximum(r0 + r1 * u, _RATE_PEAK * a)
        q = top * top + a * a
        with np.errstate(invalid="ignore", divide="ignore"):
            rate = a * top * (top * top + 4.0 * a * a) / (q * q * q)
        return np.where(a > 0, rate, 0.0)

    def tangent_spread(self, u_lo: np.ndarray, u_hi: np.ndarray) -> np.ndarray:
        """Width (rad) of the range of tangent directions over each interval [u_lo, u_hi] of the path.

        Exact: the range of a piecewise monotone function is spanned by its
        values at the interval's ends and at the joints inside it.
        """
        u_lo, u_hi = np.asarray(u_lo, dtype=float), np.asarray(u_hi, dtype=float)
        a, b = self.tangent_angle(u_lo), self.tangent_angle(u_hi)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        for u in self.joint_u:
            inside = (u_lo < u) & (u < u_hi)
            if np.any(inside):
                value = float(self.tangent_angle(np.array(u)))
                lo = np.where(inside, np.minimum(lo, value), lo)
                hi = np.where(inside, np.maximum(hi, value), hi)
        return hi - lo


    def param(self, s):
        s = np.asarray(s, dtype=float)
        which = np.searchsorted(self.joint_s, s, side="right")
        out = np.empty(s.shape, dtype=float)
        for k, piece in enumerate(self.pieces):
            mask = which == k
            if np.any(mask):
                local = piece.param(self.ref_local_s[k] + (s[mask] - self.ref_s[k]))
                out[mask] = self.ref_u[k] + (local - self.ref_local_u[k])
        return out
