"""The outer surface of a union of convex primitives, cut exactly along their intersections.

See :func:`union_panels`; the primitives are those of :mod:`moorsim.hydro.primitives`.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from moorsim.errors import GeometryError

from .panels import clip_polygon, drop_degenerate, panel_normals, polygon_area, polygon_quads


def _split_by_solid(poly: np.ndarray, normals: np.ndarray, offsets: np.ndarray,
                    tol: float) -> tuple[list[np.ndarray], np.ndarray | None]:
    """Split a convex planar polygon by a convex solid ``{p : N p <= d}`` (m).

    Returns the convex pieces outside the solid's interior (one per cutting face, at most)
    and the piece inside its closure (None if there is none). Corners within ``tol`` of a
    face plane count as on it, so a polygon lying in a face of the solid is "inside" that
    face's half-space and is split by the other faces only.
    """
    dist = poly @ normals.T - offsets  # (corners, faces)
    # wholly beyond one face (not merely lying in its plane): not cut at all
    if np.any(np.all(dist >= -tol, axis=0) & np.any(dist > tol, axis=0)):
        return [poly], None
    outside: list[np.ndarray] = []
    cur = poly
    for n, d in zip(normals, offsets):
        s = cur @ n - d
        s[np.abs(s) <= tol] = 0.0
        if np.all(s <= 0.0):
            continue
        if np.all(s >= 0.0):
            outside.append(cur)
            return outside, None
        outside.append(clip_polygon(cur, s, True))
        cur = clip_polygon(cur, s, False)
    if polygon_area(cur) <= tol * tol:
        # the solid only touches the polygon (along an edge or at a corner): leave it whole,
        # rather than in the pieces the face planes crossing it cut
        return [poly], None
    return outside, cur


def _inside(normals: np.ndarray, offsets: np.ndarray, point: np.ndarray) -> bool:
    """Whether ``point`` (m) is in the open interior of the convex solid ``{p : N p < d}``."""
    return bool(np.all(normals @ point < offsets))


def union_panels(primitives: Sequence[Any], panel_size: float) -> np.ndarray:
    """Panels on the outer surface of the union of convex solid primitives.

    Each panel of primitive ``i`` is cut exactly along the faces of every other primitive
    ``j`` it crosses (convex polygon clipping against the solid ``j`` *as panelled*: a
    vertical cylinder is its ``n_theta``-gon prism, :meth:`VerticalCylinder.halfspaces`), so
    that the union's surface is closed along the intersection lines at any panel size (no
    gap, no overlap). A piece with centroid ``c`` and outward normal ``n`` is then kept
    unless

    * ``c + eps n`` lies inside another primitive (the piece is inside the union, or on
      an internal interface such as a column standing on a heave plate), or
    * ``c - eps n`` lies inside a primitive of lower index (two coincident faces pointing
      the same way, e.g. a pontoon bottom flush with a heave-plate bottom: only the first
      primitive's piece is kept).

    A cut piece is a convex polygon, panelled as a fan of quadrilaterals (and a triangle):
    panels along an intersection line can be narrower than ``panel_size``.

    Parameters
    ----------
    primitives : list
        Convex solids with ``panels`` and ``halfspaces`` (``VerticalCylinder``, ``Box``,
        ``CircularMember``).
    panel_size : float
        Target panel edge length (m).

    Returns
    -------
    numpy.ndarray
        (n, 4, 3) panels, normals pointing into the water.
    """
    for prim in primitives:
        if not hasattr(prim, "halfspaces"):
            raise GeometryError(f"union_panels: {type(prim).__name__} is not a convex primitive "
                                "(VerticalCylinder, Box or CircularMember)")
    eps = 1e-4 * panel_size
    tol = 1e-9 * panel_size
    solids = [prim.halfspaces(panel_size) for prim in primitives]
    panels = [prim.panels(panel_size) for prim in primitives]
    boxes = [(q.reshape(-1, 3).min(axis=0) - eps, q.reshape(-1, 3).max(axis=0) + eps) for q in panels]
    kept = []
    for i, q in enumerate(panels):
        for quad in q:
            n = panel_normals(quad[None])[0]
            pieces = [quad]
            for j, (normals, offsets) in enumerate(solids):
                # bounding boxes apart: solid j cannot cut the panel
                if j == i or np.any(quad.max(axis=0) < boxes[j][0]) or np.any(quad.min(axis=0) > boxes[j][1]):
                    continue
                new = []
                for piece in pieces:
                    outside, inner = _split_by_solid(piece, normals, offsets, tol)
                    if inner is None:
                        new += outside
                        continue
                    c = inner.mean(axis=0)
                    if _inside(normals, offsets, c + eps * n) or (j < i and _inside(normals, offsets, c - eps * n)):
                        new += outside
                    else:  # the part in solid j's closure stays too: the piece is not cut
                        new.append(piece)
                pieces = new
            for piece in pieces:
                kept += polygon_quads(piece, tol)
    if not kept:
        return np.zeros((0, 4, 3))
    return drop_degenerate(np.asarray(kept), tol=1e-12 * panel_size**2)
