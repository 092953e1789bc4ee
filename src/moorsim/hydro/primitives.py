"""Convex solid primitives a hull is built from, each able to panel its own surface.

A primitive knows its panels (quadrilaterals of a target edge length, normals into the
water), whether points lie inside it (``contains``) and, for the convex ones the union
clips against, its faces as half-spaces *as panelled* (``halfspaces``: a circle is the
polygon its panels form). :func:`moorsim.hydro.panel_union.union_panels` unites them.
All lengths in metres, body coordinates, z = 0 at the waterline.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from moorsim.errors import GeometryError

from .panels import (clip_polygon, drop_degenerate, grid_quads, n_divisions, orient_outward, panel_centroids,
                     polygon_area, polygon_quads)


@dataclass(frozen=True)
class VerticalCylinder:
    """Solid vertical circular cylinder, ``z_bottom <= z <= z_top`` (m).

    ``top_cap`` is False for a column that pierces the free surface (its top
    is the waterplane, which is not a wetted panel); ``bottom_cap`` is False
    for a column standing on another member.  ``top_hole_radius`` leaves the
    centre of the top cap open (an annulus), where a narrower column stands,
    so that the panel edges follow the intersection circle exactly (give both
    members the same ``n_theta``, the number of panels around).
    """

    x: float
    y: float
    radius: float
    z_bottom: float
    z_top: float
    top_cap: bool = False
    bottom_cap: bool = True
    top_hole_radius: float = 0.0
    n_theta: int | None = None

    def _n_theta(self, panel_size: float) -> int:
        n_theta = self.n_theta or n_divisions(2.0 * np.pi * self.radius, panel_size, minimum=8)
        return n_theta + n_theta % 2  # even, so that the panelling is symmetric about y = 0

    def halfspaces(self, panel_size: float) -> tuple[np.ndarray, np.ndarray]:
        """The panelled solid, an ``n_theta``-gon prism, as ``{p : N p <= d}``: ``(N (m, 3), d (m,) in m)``.

        The wall panels are the chords of the circle between the angles ``2 pi k / n_theta``,
        so this prism (not the circular cylinder) is the solid the panels bound.
        """
        n_theta = self._n_theta(panel_size)
        mid = 2.0 * np.pi * (np.arange(n_theta) + 0.5) / n_theta
        normals = np.zeros((n_theta + 2, 3))
        normals[:n_theta, 0], normals[:n_theta, 1] = np.cos(mid), np.sin(mid)
        offsets = np.empty(n_theta + 2)
        offsets[:n_theta] = normals[:n_theta, 0] * self.x + normals[:n_theta, 1] * self.y \
            + self.radius * np.cos(np.pi / n_theta)
        normals[n_theta, 2], offsets[n_theta] = 1.0, self.z_top
        normals[n_theta + 1, 2], offsets[n_theta + 1] = -1.0, -self.z_bottom
        return normals, offsets

    def panels(self, panel_size: float) -> np.ndarray:
        r, h = self.radius, self.z_top - self.z_bottom
        n_theta = self._n_theta(panel_size)
        n_z = n_divisions(h, panel_size)
        theta = np.linspace(0.0, 2.0 * np.pi, n_theta + 1)
        z = np.linspace(self.z_bottom, self.z_top, n_z + 1)
        tt, zz = np.meshgrid(theta, z, indexing="ij")
        wall = np.stack([self.x + r * np.cos(tt), self.y + r * np.sin(tt), zz], axis=-1)
        quads = [grid_quads(wall)]
        caps = ([(self.z_bottom, 0.0)] if self.bottom_cap else []) + \
            ([(self.z_top, self.top_hole_radius)] if self.top_cap else [])
        for zc, r_in in caps:
            rr = np.linspace(r_in, r, n_divisions(r - r_in, panel_size) + 1)
            tr, rr2 = np.meshgrid(theta, rr, indexing="ij")
            disk = np.stack(
                [self.x + rr2 * np.cos(tr), self.y + rr2 * np.sin(tr), np.full_like(tr, zc)], axis=-1
            )
            quads.append(drop_degenerate(grid_quads(disk)))
        q = np.concatenate(quads)
        c = panel_centroids(q)
        outward = np.zeros_like(c)
        # wall panels have their centroid strictly between the two cap planes
        on_wall = (c[:, 2] > self.z_bottom + 1e-9) & (c[:, 2] < self.z_top - 1e-9)
        outward[on_wall, 0] = c[on_wall, 0] - self.x
        outward[on_wall, 1] = c[on_wall, 1] - self.y
        outward[~on_wall, 2] = np.where(c[~on_wall, 2] < 0.5 * (self.z_bottom + self.z_top), -1.0, 1.0)
        return orient_outward(q, outward)

    def contains(self, points: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(points)
        rad = np.hypot(p[:, 0] - self.x, p[:, 1] - self.y)
        return (rad < self.radius) & (p[:, 2] > self.z_bottom) & (p[:, 2] < self.z_top)


@dataclass(frozen=True)
class Box:
    """Solid rectangular box, possibly rotated about the vertical.

    ``center`` is the centre of the box (m); ``length`` is along the horizontal
    unit vector at angle ``heading`` (rad from +x), ``width`` across it,
    ``height`` vertical.  ``top_cap`` as for :class:`VerticalCylinder`.
    """

    center: tuple[float, float, float]
    length: float
    width: float
    height: float
    heading: float = 0.0
    top_cap: bool = True

    def _axes(self) -> np.ndarray:
        c, s = np.cos(self.heading), np.sin(self.heading)
        return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])

    def panels(self, panel_size: float) -> np.ndarray:
        half = 0.5 * np.array([self.length, self.width, self.height])
        n = [n_divisions(2.0 * h, panel_size) for h in half]
        faces = []
        # (normal axis, sign) for the six faces; the two in-plane axes span the face.
        for axis in range(3):
            for sign in (-1.0, 1.0):
                if axis == 2 and sign > 0 and not self.top_cap:
                    continue
                a, b = [k for k in range(3) if k != axis]
                ua = np.linspace(-half[a], half[a], n[a] + 1)
                ub = np.linspace(-half[b], half[b], n[b] + 1)
                aa, bb = np.meshgrid(ua, ub, indexing="ij")
                local = np.zeros(aa.shape + (3,))
                local[..., a], local[..., b], local[..., axis] = aa, bb, sign * half[axis]
                q = grid_quads(local)
                outward = np.zeros((q.shape[0], 3))
                outward[:, axis] = sign
                faces.append(orient_outward(q, outward))
        local = np.concatenate(faces)
        return local @ self._axes() + np.asarray(self.center, dtype=float)

    def halfspaces(self, panel_size: float) -> tuple[np.ndarray, np.ndarray]:
        """The box as ``{p : N p <= d}``: ``(N (6, 3), d (6,) in m)`` (``panel_size`` unused)."""
        axes = self._axes()
        half = 0.5 * np.array([self.length, self.width, self.height])
        normals = np.concatenate([axes, -axes])
        offsets = normals @ np.asarray(self.center, dtype=float) + np.concatenate([half, half])
        return normals, offsets

    def contains(self, points: np.ndarray) -> np.ndarray:
        p = (np.atleast_2d(points) - np.asarray(self.center, dtype=float)) @ self._axes().T
        half = 0.5 * np.array([self.length, self.width, self.height])
        return np.all(np.abs(p) < half, axis=1)


@dataclass(frozen=True)
class PowerLawHull:
    """Ship-shaped solid with half-breadth ``y = B/2 (1 - |2x/L|^p)(1 - (-z/T)^q)``.

    ``p = q = 2`` is the Wigley-type parabolic hull; large exponents give a
    box-like hull with a long parallel middle body, a flat bottom and rounded
    (elliptic-like) ends and bilges.  Block coefficient ``p q / ((p+1)(q+1))``,
    waterplane coefficient ``p / (p + 1)``.  The hull spans ``-T <= z <= 0``
    (immersed part only) and is centred at ``(x0, y0)``.
    """

    length: float
    breadth: float
    draft: float
    p: float
    q: float
    x0: float = 0.0
    y0: float = 0.0

    def _half_breadth(self, xi: np.ndarray, zeta: np.ndarray) -> np.ndarray:
        return 0.5 * self.breadth * (1.0 - np.abs(xi) ** self.p) * (1.0 - zeta**self.q)

    def panels(self, panel_size: float) -> np.ndarray:
        L, B, T = self.length, self.breadth, self.draft
        # x-stations equally spaced along the waterline arclength, so that the
        # rounded ends get as many panels per metre as the parallel body.
        xi_dense = np.linspace(-1.0, 1.0, 4001)
        y_wl = self._half_breadth(xi_dense, np.zeros_like(xi_dense))
        s_wl = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(xi_dense) * L / 2, np.diff(y_wl)))])
        n_x = n_divisions(s_wl[-1], panel_size, minimum=4)
        xi = np.interp(np.linspace(0.0, s_wl[-1], n_x + 1), s_wl, xi_dense)
        # girth points at each station equally spaced in arclength (bilge resolved).
        zeta_dense = np.linspace(0.0, 1.0, 2001)
        girth_max = np.sum(np.hypot(np.diff(zeta_dense) * T, np.diff(self._half_breadth(0.0, zeta_dense))))
        n_s = n_divisions(girth_max, panel_size, minimum=2)
        grid = np.zeros((n_x + 1, n_s + 1, 3))
        for i, xv in enumerate(xi):
            y_sec = self._half_breadth(xv, zeta_dense)
            s_sec = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(zeta_dense) * T, np.diff(y_sec)))])
            zeta = np.interp(np.linspace(0.0, s_sec[-1], n_s + 1), s_sec, zeta_dense)
            grid[i, :, 0] = self.x0 + 0.5 * L * xv
            grid[i, :, 1] = self._half_breadth(xv, zeta)
            grid[i, :, 2] = -T * zeta
        quads = []
        for side in (1.0, -1.0):
            g = grid.copy()
            g[..., 1] = self.y0 + side * grid[..., 1]
            q = drop_degenerate(grid_quads(g))
            outward = np.zeros((q.shape[0], 3))
            outward[:, 1] = side
            # near the ends and the keel the outward direction is not +-y: use the
            # local surface gradient of F = |y - y0| - h(x, z), always outward.
            c = panel_centroids(q)
            eps = 1e-6
            xi_c = np.clip(2.0 * (c[:, 0] - self.x0) / L, -1 + eps, 1 - eps)
            zeta_c = np.clip(-c[:, 2] / T, eps, 1 - eps)
            dh_dxi = -0.5 * B * self.p * np.sign(xi_c) * np.abs(xi_c) ** (self.p - 1) * (1 - zeta_c**self.q)
            dh_dzeta = -0.5 * B * self.q * zeta_c ** (self.q - 1) * (1 - np.abs(xi_c) ** self.p)
            outward[:, 0] = -dh_dxi * 2.0 / L
            outward[:, 2] = dh_dzeta / T
            quads.append(orient_outward(q, outward))
        return np.concatenate(quads)

    def contains(self, points: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(points)
        xi = 2.0 * (p[:, 0] - self.x0) / self.length
        zeta = -p[:, 2] / self.draft
        inside = (np.abs(xi) < 1.0) & (zeta > 0.0) & (zeta < 1.0)
        h = np.where(inside, self._half_breadth(np.clip(xi, -1, 1), np.clip(zeta, 0, 1)), 0.0)
        return inside & (np.abs(p[:, 1] - self.y0) < h)


@dataclass(frozen=True)
class PointedPontoon:
    """Flat-bottomed, wall-sided pontoon with pointed, raked ends (all faces planar).

    Waterline outline: a hexagon of overall ``length`` L and ``breadth`` B whose two
    ends taper in plan to a point over ``end_length`` e (a rectangle of length
    ``L - 2e`` between triangles).  Below the waterline every end face is raked: at
    depth ``zeta T`` (``0 <= zeta <= 1``) the outline is the same hexagon with each
    end moved inwards by ``rake * zeta`` (the stem slopes back by ``rake`` over the
    draft T).  Section area at depth ``zeta T``: ``B (L - e - 2 rake zeta)``; hence

    - waterplane area ``B (L - e)`` (waterplane coefficient ``1 - e/L``),
    - volume ``B T (L - e - rake)`` (block coefficient ``1 - (e + rake)/L``),
    - centre of buoyancy ``z_b = -T ((L - e)/2 - 2 rake/3) / (L - e - rake)``.

    Since every face is planar, the panels reproduce the solid exactly at any panel
    size (the mesh's volume and waterplane do not depend on the resolution).
    """

    length: float
    breadth: float
    draft: float
    end_length: float
    rake: float
    x0: float = 0.0
    y0: float = 0.0

    def _outline(self, zeta: float) -> np.ndarray:
        """(6, 2) hexagon (x, y) at depth ``zeta T``, counter-clockwise from the aft apex."""
        L, B, e = self.length, self.breadth, self.end_length
        xa = 0.5 * L - self.rake * zeta  # apex
        xs = xa - e  # shoulder
        return np.array([[-xa, 0.0], [-xs, -0.5 * B], [xs, -0.5 * B], [xa, 0.0], [xs, 0.5 * B], [-xs, 0.5 * B]])

    def panels(self, panel_size: float) -> np.ndarray:
        T = self.draft
        top = self._outline(0.0)
        n_edge = [n_divisions(float(np.hypot(*(top[(k + 1) % 6] - top[k]))), panel_size) for k in range(6)]
        n_z = n_divisions(T, panel_size, minimum=2)
        zetas = np.linspace(0.0, 1.0, n_z + 1)
        off = np.array([self.x0, self.y0])
        quads = []
        for k in range(6):  # side faces: one planar quadrilateral per outline edge
            f = np.linspace(0.0, 1.0, n_edge[k] + 1)
            grid = np.zeros((f.size, zetas.size, 3))
            for j, zeta in enumerate(zetas):
                o = self._outline(zeta)
                a, b = o[k], o[(k + 1) % 6]
                grid[:, j, :2] = off + a[None] + f[:, None] * (b - a)[None]
                grid[:, j, 2] = -T * zeta
            q = drop_degenerate(grid_quads(grid))
            d = top[(k + 1) % 6] - top[k]
            outward = np.zeros((q.shape[0], 3))
            outward[:, 0], outward[:, 1] = d[1], -d[0]  # the outline runs counter-clockwise
            quads.append(orient_outward(q, outward))
        # flat bottom: stations along x at the side edges' points, straight across in y
        bot = self._outline(1.0)
        xa, xs = bot[3, 0], bot[2, 0]
        x_end = np.linspace(xs, xa, n_edge[2] + 1)  # shoulder -> apex (edge 2)
        x_mid = np.linspace(-xs, xs, n_edge[1] + 1)  # the side (edge 1)
        xst = np.concatenate([-x_end[::-1], x_mid[1:-1], x_end])
        half = np.where(np.abs(xst) <= xs + 1e-12, 0.5 * self.breadth,
                        0.5 * self.breadth * (xa - np.abs(xst)) / max(xa - xs, 1e-300))
        n_y = n_divisions(self.breadth, panel_size)
        fy = np.linspace(-1.0, 1.0, n_y + 1)
        grid = np.zeros((xst.size, fy.size, 3))
        grid[..., 0] = self.x0 + xst[:, None]
        grid[..., 1] = self.y0 + half[:, None] * fy[None, :]
        grid[..., 2] = -T
        q = drop_degenerate(grid_quads(grid))
        outward = np.zeros((q.shape[0], 3))
        outward[:, 2] = -1.0
        quads.append(orient_outward(q, outward))
        return np.concatenate(quads)

    def contains(self, points: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(points)
        zeta = -p[:, 2] / self.draft
        x = np.abs(p[:, 0] - self.x0)
        y = np.abs(p[:, 1] - self.y0)
        xa = 0.5 * self.length - self.rake * zeta
        xs = xa - self.end_length
        inside_mid = x <= xs
        inside_end = (x > xs) & (x < xa) & (y < 0.5 * self.breadth * (xa - x) / self.end_length)
        return (zeta > 0.0) & (zeta < 1.0) & (y < 0.5 * self.breadth) & (inside_mid | inside_end)


@dataclass(frozen=True)
class CircularMember:
    """Solid circular member (brace, pontoon, inclined column) between two points, cut at ``z = z_cut``.

    The member's axis runs from ``start`` to ``end`` (m, body coordinates); it is
    panelled as the ``n_theta``-gon prism inscribed in the circle of ``radius`` (m)
    about that axis, with flat end caps perpendicular to it, and only its part
    ``z <= z_cut`` is a solid here (a member crossing the waterline is cut on it like a
    column: the waterplane section is not panelled). The prism is convex, so the member
    takes part in :func:`union_panels`; an end buried in another member is removed
    there, the wall is cut along the exact intersection lines.

    The polygon's corners are at the angles ``2 pi k / n_theta`` from the unit vector
    ``e1`` normal to the axis (:meth:`frame`): in the vertical plane through the axis,
    on the upper side, for a non-vertical member; ``+x`` for a vertical one.
    """

    start: tuple[float, float, float]
    end: tuple[float, float, float]
    radius: float
    n_theta: int | None = None
    z_cut: float = 0.0

    def frame(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """``(axis unit vector, e1, e2, length in m)``: a right-handed frame ``e1 x e2 = axis``."""
        a, b = np.asarray(self.start, dtype=float), np.asarray(self.end, dtype=float)
        length = float(np.linalg.norm(b - a))
        if not length > 0.0:
            raise GeometryError(f"CircularMember: start and end coincide ({list(a)}), a member needs a length")
        u = (b - a) / length
        horiz = np.cross(u, [0.0, 0.0, 1.0])
        if np.linalg.norm(horiz) < 1e-12:
            e1 = np.array([1.0, 0.0, 0.0]) - u[0] * u
        else:
            e1 = np.cross(horiz, u)  # in the vertical plane through the axis, pointing up
        e1 /= np.linalg.norm(e1)
        return u, e1, np.cross(u, e1), length

    def _n_theta(self, panel_size: float) -> int:
        return self.n_theta or n_divisions(2.0 * np.pi * self.radius, panel_size, minimum=8)

    def is_immersed(self) -> bool:
        """Whether any of the member lies below ``z_cut`` (a member wholly above it adds nothing)."""
        u, e1, e2, _ = self.frame()
        lowest = min(self.start[2], self.end[2]) - self.radius * float(np.hypot(e1[2], e2[2]))
        return lowest < self.z_cut

    def halfspaces(self, panel_size: float) -> tuple[np.ndarray, np.ndarray]:
        """The panelled solid (prism below ``z_cut``) as ``{p : N p <= d}``: ``(N (m, 3), d (m,) in m)``."""
        u, e1, e2, _ = self.frame()
        n_theta = self._n_theta(panel_size)
        mid = 2.0 * np.pi * (np.arange(n_theta) + 0.5) / n_theta
        a, b = np.asarray(self.start, dtype=float), np.asarray(self.end, dtype=float)
        side = np.cos(mid)[:, None] * e1[None] + np.sin(mid)[:, None] * e2[None]
        normals = np.concatenate([side, [u, -u, [0.0, 0.0, 1.0]]])
        offsets = np.concatenate([side @ a + self.radius * np.cos(np.pi / n_theta),
                                  [u @ b, -(u @ a), self.z_cut]])
        return normals, offsets

    def panels(self, panel_size: float) -> np.ndarray:
        u, e1, e2, length = self.frame()
        a = np.asarray(self.start, dtype=float)
        r = self.radius
        n_theta = self._n_theta(panel_size)
        theta = np.linspace(0.0, 2.0 * np.pi, n_theta + 1)
        ring = np.cos(theta)[:, None] * e1[None] + np.sin(theta)[:, None] * e2[None]  # (n + 1, 3)
        s = np.linspace(0.0, length, n_divisions(length, panel_size) + 1)
        wall = a + r * ring[:, None, :] + s[None, :, None] * u
        q_wall = grid_quads(wall)
        quads = [orient_outward(q_wall, panel_centroids(q_wall) - (a + np.outer(
            (panel_centroids(q_wall) - a) @ u, u)))]
        rr = np.linspace(0.0, r, n_divisions(r, panel_size) + 1)
        for s_cap, sign in ((0.0, -1.0), (length, 1.0)):
            disk = a + s_cap * u + rr[None, :, None] * ring[:, None, :]
            q = drop_degenerate(grid_quads(disk))
            quads.append(orient_outward(q, np.tile(sign * u, (len(q), 1))))
        q = np.concatenate(quads)
        z = q[..., 2]
        tol = 1e-9 * max(panel_size, r)
        below = np.all(z <= self.z_cut + tol, axis=1)
        cut = ~below & np.any(z < self.z_cut - tol, axis=1)
        pieces = [q[below]]
        for quad in q[cut]:
            sd = quad[:, 2] - self.z_cut
            sd[np.abs(sd) <= tol] = 0.0
            poly = clip_polygon(quad, sd, keep_positive=False)
            if len(poly) >= 3 and polygon_area(poly) > tol * tol:
                pieces.append(np.asarray(polygon_quads(poly, tol)).reshape(-1, 4, 3))
        return np.concatenate(pieces)

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Whether points are strictly inside the circular member, below ``z_cut``."""
        p = np.atleast_2d(points) - np.asarray(self.start, dtype=float)
        u, _, _, length = self.frame()
        s = p @ u
        rad = np.linalg.norm(p - s[:, None] * u, axis=1)
        return (rad < self.radius) & (s > 0.0) & (s < length) & (p[:, 2] + self.start[2] < self.z_cut)


Primitive = VerticalCylinder | Box | PowerLawHull | PointedPontoon | CircularMember
