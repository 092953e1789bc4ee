"""Low-level panelling: quadrilateral panels as arrays, and structured grids of them.

The hull generators of :mod:`moorsim.hydro.meshes` are built from a few solid
*primitives* (:mod:`moorsim.hydro.primitives`: vertical cylinders, boxes, power-law
hulls, pointed pontoons, circular members between two points), each panelled with the
grids of this module; :func:`moorsim.hydro.panel_union.union_panels` keeps the panels on
the outer surface of their union.

Panels are plain ``(n, 4, 3)`` float arrays (four corners in order); the outward
normal (into the water) is ``(p2 - p0) x (p3 - p1)`` normalised, which is the
convention of Capytaine's quadrilaterals.  All lengths are in metres.
"""
from __future__ import annotations

import numpy as np

from moorsim.errors import GeometryError



def panel_normals(quads: np.ndarray) -> np.ndarray:
    """Unit normals of quadrilateral panels (cross product of the diagonals)."""
    n = np.cross(quads[:, 2] - quads[:, 0], quads[:, 3] - quads[:, 1])
    norm = np.linalg.norm(n, axis=1)
    norm[norm == 0.0] = 1.0
    return n / norm[:, None]


def panel_centroids(quads: np.ndarray) -> np.ndarray:
    """Vertex-average centres of quadrilateral panels."""
    return quads.mean(axis=1)


def panel_areas(quads: np.ndarray) -> np.ndarray:
    """Areas of (possibly non-planar) quadrilaterals: half the diagonal cross product."""
    return 0.5 * np.linalg.norm(
        np.cross(quads[:, 2] - quads[:, 0], quads[:, 3] - quads[:, 1]), axis=1
    )


def grid_quads(points: np.ndarray) -> np.ndarray:
    """Quadrilaterals of a structured ``(nu + 1, nv + 1, 3)`` grid of points."""
    p = np.asarray(points, dtype=float)
    return np.stack([p[:-1, :-1], p[1:, :-1], p[1:, 1:], p[:-1, 1:]], axis=2).reshape(-1, 4, 3)


def orient_outward(quads: np.ndarray, outward: np.ndarray) -> np.ndarray:
    """Reverse the corner order of the panels whose normal opposes ``outward``.

    Parameters
    ----------
    quads : numpy.ndarray
        (n, 4, 3) panels.
    outward : numpy.ndarray
        (n, 3) a direction known to point out of the solid at each panel.
    """
    flip = np.einsum("ij,ij->i", panel_normals(quads), outward) < 0.0
    out = quads.copy()
    out[flip] = out[flip][:, ::-1]
    return out


def n_divisions(length: float, panel_size: float, minimum: int = 1) -> int:
    """Number of panels of at most ``panel_size`` along ``length`` (at least ``minimum``)."""
    if panel_size <= 0.0 or not np.isfinite(panel_size):
        raise GeometryError(f"panel_size must be a positive length in m, got {panel_size!r}")
    return max(minimum, int(np.ceil(length / panel_size - 1e-9)))


def drop_degenerate(quads: np.ndarray, tol: float = 1e-10) -> np.ndarray:
    """Remove panels of zero area (collapsed rows of a structured grid)."""
    return quads[panel_areas(quads) > tol]


def clip_polygon(poly: np.ndarray, s: np.ndarray, keep_positive: bool) -> np.ndarray:
    """The part of a convex planar polygon ``(m, 3)`` where the signed distance ``s`` is >= 0 (or <= 0).

    Sutherland-Hodgman on one plane; ``s`` (m) is the signed distance of each corner, already
    snapped to 0 within the tolerance, so that corners on the plane are shared by both parts.
    """
    sg = s if keep_positive else -s
    out = []
    m = len(poly)
    for k in range(m):
        a, b, sa, sb = poly[k], poly[(k + 1) % m], sg[k], sg[(k + 1) % m]
        if sa >= 0.0:
            out.append(a)
        if (sa > 0.0 > sb) or (sa < 0.0 < sb):
            out.append(a + (sa / (sa - sb)) * (b - a))
    return np.asarray(out).reshape(-1, 3)


def polygon_area(poly: np.ndarray) -> float:
    """Area of a planar polygon ``(m, 3)`` (m^2)."""
    if len(poly) < 3:
        return 0.0
    return 0.5 * float(np.linalg.norm(np.sum(np.cross(poly, np.roll(poly, -1, axis=0)), axis=0)))


def polygon_quads(poly: np.ndarray, tol: float) -> list[np.ndarray]:
    """A convex planar polygon as a fan of quadrilaterals (a triangle has its last corner twice).

    Repeated and collinear corners are removed first, so no panel is degenerate.
    """
    pts = [p for k, p in enumerate(poly) if np.linalg.norm(p - poly[k - 1]) > tol]
    changed = True
    while changed and len(pts) >= 3:
        changed = False
        for k in range(len(pts)):
            a, b, c = pts[k - 1], pts[k], pts[(k + 1) % len(pts)]
            if np.linalg.norm(np.cross(b - a, c - b)) <= tol * max(np.linalg.norm(c - a), tol):
                del pts[k]
                changed = True
                break
    quads = []
    k = 1
    while len(pts) - k >= 3:  # corners 0, k, k+1, k+2
        quads.append(np.array([pts[0], pts[k], pts[k + 1], pts[k + 2]]))
        k += 2
    if len(pts) - k == 2:
        quads.append(np.array([pts[0], pts[k], pts[k + 1], pts[k + 1]]))
    return quads
