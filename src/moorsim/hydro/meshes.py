"""Hull meshes for the BEM solver, from main dimensions or from a mesh file.

Every generator returns a Capytaine :class:`capytaine.Mesh` of the **immersed
hull only** (``z <= 0``, the waterplane is not panelled), in the body frame of
moorsim (x forward, y to port, z up, origin on the still waterline), with
normals pointing into the water.  The irregular-frequency lid is added by
:mod:`moorsim.hydro.bem`, not here, so that one hull mesh can be run with or
without it.

Resolution is set by ``panel_size``, the target panel edge length (m).  The
defaults are deliberately coarse (about 16 panels along the largest
horizontal dimension) so that tests run in seconds; production runs should
use a panel size of at most 1/8 of the shortest wavelength of interest and
check convergence by halving it.

Geometries (all lengths in m):

- :func:`box_barge`: rectangular barge ``L x B x T``.
- :func:`ship_hull`: "power-law Wigley" hull: half-breadth
  ``y = B/2 (1 - |2x/L|^p)(1 - (-z/T)^q)``.  ``p = q = 2`` is the classic
  parabolic Wigley form (Cb = 4/9); larger exponents give a long parallel
  middle body, flat bottom and rounded ends.  The exponents follow from the
  block coefficient ``Cb = pq/((p+1)(q+1))`` and, optionally, the waterplane
  coefficient ``Cwp = p/(p+1)``; without ``Cwp``, ``p = q``.
- :func:`multihull`: ``n`` identical demihulls (box or power-law) side by side,
  e.g. the floating-PV pentamaran of case C.
- :func:`semisubmersible`: column-stabilised floater: ``n`` vertical columns on
  a circle, optional heave plates (short wide cylinders at the keel) and
  rectangular ring pontoons between neighbouring columns, optional centre
  column, and circular braces between any two points (OC4-DeepCwind's pontoons and
  cross braces).  The parts are united by :func:`moorsim.hydro.panel_union.union_panels`;
  the ``y < 0`` side (and ``x < 0`` for an even ``n``) is then panelled as the
  mirror image of the other, so that the hull's symmetry can be used.
- :func:`spar`: a hull of revolution about z from a profile of (radius, z)
  points, waterline to keel: spars with tapers, steps and heave plates (e.g.
  the OC3-Hywind spar).
- :func:`hemisphere` and :func:`vertical_cylinder`: validation shapes.
- :func:`with_symmetries`: the same hull as Capytaine's reflection-symmetric mesh
  (half or quarter stored, the BEM solve exploits it) when it is symmetric about
  ``y = 0`` and/or ``x = 0`` (the box, ship, multihull and semi-submersible are);
  :func:`moorsim.hydro.bem.run_bem` applies it.
- :func:`load_mesh`: any file Capytaine 3 reads (``.gdf`` WAMIT, ``.dat``
  Nemoh, ``.hst`` Hydrostar, ``.pnl`` HAMS, ``.mar``, and through meshio ``.stl``,
  ``.msh``, ``.obj``, ``.vtk``, ...), clipped to its immersed part.
"""
from __future__ import annotations

from pathlib import Path

import capytaine as cpt
import numpy as np

from moorsim.errors import GeometryError
from moorsim.hydro.mesh_symmetry import merged_like_symmetric, symmetry_label, with_symmetries  # noqa: F401
from moorsim.hydro.panel_union import union_panels
from moorsim.hydro.panels import drop_degenerate, grid_quads, n_divisions, panel_areas, panel_centroids, panel_normals
from moorsim.hydro.primitives import Box, CircularMember, PointedPontoon, PowerLawHull, VerticalCylinder

#: Number of panels along the largest horizontal dimension used when no panel size is given.
DEFAULT_PANELS_ALONG = 16


def _positive(name: str, value: float) -> float:
    v = float(value)
    if not np.isfinite(v) or v <= 0.0:
        raise GeometryError(f"{name} must be a positive length in m, got {value!r}")
    return v


def _panel_size(panel_size: float | None, *dims: float) -> float:
    if panel_size is None:
        return max(dims) / DEFAULT_PANELS_ALONG
    return _positive("panel_size", panel_size)


def mesh_from_panels(quads: np.ndarray, name: str) -> cpt.Mesh:
    """Build a Capytaine mesh from ``(n, 4, 3)`` outward-oriented panels, with checks.

    Raises
    ------
    GeometryError
        If there are no panels, a panel is above the waterline, or the enclosed
        volume is not positive (normals pointing into the body).
    """
    quads = np.asarray(quads, dtype=float)
    if quads.ndim != 3 or quads.shape[1:] != (4, 3) or len(quads) == 0:
        raise GeometryError(f"mesh {name!r}: no panels generated (shape {quads.shape})")
    if np.max(quads[..., 2]) > 1e-9:
        raise GeometryError(f"mesh {name!r}: panels above the waterline z = 0 (max z = {quads[..., 2].max():.3g} m)")
    volume = float(np.sum(panel_centroids(quads)[:, 0] * panel_normals(quads)[:, 0] * panel_areas(quads)))
    if volume <= 0.0:
        raise GeometryError(f"mesh {name!r}: enclosed volume {volume:.4g} m^3 is not positive (normals inward?)")
    mesh = cpt.Mesh.from_list_of_faces(quads.tolist(), name=name, auto_check=False)
    return mesh


def box_barge(length: float, breadth: float, draft: float, *, panel_size: float | None = None,
              name: str = "box_barge") -> cpt.Mesh:
    """Immersed hull of a rectangular barge centred on the origin.

    Parameters
    ----------
    length, breadth, draft : float
        Length along x, breadth along y and draft (m).
    panel_size : float, optional
        Target panel edge length (m); default ``max(L, B) / 16``.
    name : str
        Mesh name.

    Returns
    -------
    capytaine.Mesh
        Sides and bottom, ``-draft <= z <= 0``.
    """
    L, B, T = _positive("length", length), _positive("breadth", breadth), _positive("draft", draft)
    h = _panel_size(panel_size, L, B)
    box = Box(center=(0.0, 0.0, -T / 2), length=L, width=B, height=T, top_cap=False)
    return mesh_from_panels(box.panels(h), name)


def _power_law_exponents(block_coefficient: float, waterplane_coefficient: float | None) -> tuple[float, float]:
    cb = float(block_coefficient)
    if not 0.0 < cb < 1.0:
        raise GeometryError(f"block_coefficient must be in (0, 1), got {block_coefficient!r} "
                            "(use box_barge for Cb = 1)")
    if waterplane_coefficient is None:
        s = np.sqrt(cb)
        return s / (1.0 - s), s / (1.0 - s)
    cwp = float(waterplane_coefficient)
    if not cb < cwp < 1.0:
        raise GeometryError(f"waterplane_coefficient must be in (Cb = {cb}, 1), got {waterplane_coefficient!r}")
    r = cb / cwp  # = q / (q + 1)
    return cwp / (1.0 - cwp), r / (1.0 - r)


def ship_hull(lpp: float, breadth: float, draft: float, block_coefficient: float, *,
              waterplane_coefficient: float | None = None, panel_size: float | None = None,
              name: str = "ship") -> cpt.Mesh:
    """Immersed hull of a ship-shaped (power-law Wigley) hull, midship at the origin.

    Half-breadth ``y(x, z) = B/2 (1 - |2x/Lpp|^p)(1 - (-z/T)^q)`` with exponents
    from ``Cb = pq/((p+1)(q+1))`` and ``Cwp = p/(p+1)`` (``p = q`` if ``Cwp`` is
    not given).  The hull is symmetric fore and aft; Lpp is also the
    waterline length.  Panels are spaced evenly along the waterline and the
    section girth, so rounded ends and bilges are resolved.

    Parameters
    ----------
    lpp, breadth, draft : float
        Length between perpendiculars, moulded breadth, draft (m).
    block_coefficient : float
        ``Cb = V / (Lpp B T)`` in (0, 1).
    waterplane_coefficient : float, optional
        ``Cwp = Awp / (Lpp B)`` in (Cb, 1).
    panel_size : float, optional
        Target panel edge length (m); default ``Lpp / 16``.
    name : str
        Mesh name.
    """
    L, B, T = _positive("lpp", lpp), _positive("breadth", breadth), _positive("draft", draft)
    p, q = _power_law_exponents(block_coefficient, waterplane_coefficient)
    hull = PowerLawHull(length=L, breadth=B, draft=T, p=p, q=q)
    return mesh_from_panels(hull.panels(_panel_size(panel_size, L, B)), name)


def multihull(n_hulls: int, hull_width: float, spacing: float, length: float, draft: float, *,
              block_coefficient: float = 1.0, waterplane_coefficient: float | None = None,
              form: str = "auto", panel_size: float | None = None, name: str = "multihull") -> cpt.Mesh:
    """Immersed hulls of ``n`` identical parallel demihulls (pontoon floater).

    Demihull ``k`` is centred at ``y_k = (k - (n - 1)/2) * spacing``; the overall
    breadth is ``(n - 1) * spacing + hull_width``.  Example, the floating-PV
    pentamaran of case C: ``multihull(5, 0.74, 2.80, 3.24, 0.12)`` (overall
    breadth 11.94 m).

    Parameters
    ----------
    n_hulls : int
        Number of demihulls (>= 1).
    hull_width, spacing, length, draft : float
        Demihull breadth, centre-to-centre spacing, length and draft (m).
    block_coefficient : float
        Of one demihull; 1 gives rectangular (box) demihulls, < 1 power-law
        demihulls as in :func:`ship_hull` (``form="auto"``).
    waterplane_coefficient : float, optional
        Of one demihull (power-law and pointed demihulls).
    form : {"auto", "pointed"}
        ``"pointed"``: flat-bottomed, wall-sided demihulls with ends pointed in plan and
        raked below the waterline (:class:`moorsim.hydro.primitives.PointedPontoon`, all faces
        planar, so the mesh has the exact volume and waterplane at any panel size): end
        taper ``e = L (1 - Cwp)``, rake ``L (Cwp - Cb)``; needs ``0.5 <= Cb <= Cwp < 1``.
        Example, case C with its given waterplane 9.65 m2 and displacement 1094.17 kg:
        ``Cwp = 9.65 / (5 * 3.24 * 0.74) = 0.80497``, ``Cb = (1094.17 / 1025) /
        (5 * 3.24 * 0.74 * 0.12) = 0.74205``.
    panel_size : float, optional
        Target panel edge length (m); default ``max(length, overall breadth) / 16``.
    name : str
        Mesh name.
    """
    if int(n_hulls) != n_hulls or n_hulls < 1:
        raise GeometryError(f"n_hulls must be a positive integer, got {n_hulls!r}")
    n = int(n_hulls)
    w, L, T = _positive("hull_width", hull_width), _positive("length", length), _positive("draft", draft)
    s = _positive("spacing", spacing) if n > 1 else float(spacing)
    if n > 1 and s <= w:
        raise GeometryError(f"spacing {s} m must exceed hull_width {w} m (demihulls would overlap)")
    h = _panel_size(panel_size, L, (n - 1) * s + w)
    if form not in ("auto", "pointed"):
        raise GeometryError(f"form = {form!r}: expected 'auto' or 'pointed'")
    if form == "pointed":
        cb, cwp = float(block_coefficient), waterplane_coefficient
        if cwp is None or not (0.5 <= cb <= cwp < 1.0):
            raise GeometryError(f"form 'pointed': needs 0.5 <= block_coefficient <= waterplane_coefficient < 1, got "
                                f"block_coefficient {cb}, waterplane_coefficient {cwp}")
    prims = []
    for k in range(n):
        yk = (k - (n - 1) / 2) * s
        if form == "pointed":
            prims.append(PointedPontoon(length=L, breadth=w, draft=T, end_length=L * (1.0 - cwp),
                                        rake=L * (cwp - cb), y0=yk))
        elif block_coefficient >= 1.0:
            if waterplane_coefficient is not None and waterplane_coefficient < 1.0:
                raise GeometryError("waterplane_coefficient < 1 needs block_coefficient < 1")
            prims.append(Box(center=(0.0, yk, -T / 2), length=L, width=w, height=T, top_cap=False))
        else:
            p, q = _power_law_exponents(block_coefficient, waterplane_coefficient)
            prims.append(PowerLawHull(length=L, breadth=w, draft=T, p=p, q=q, y0=yk))
    return mesh_from_panels(np.concatenate([pr.panels(h) for pr in prims]), name)


def semisubmersible(column_diameter: float, column_spacing: float, draft: float, *,
                    n_columns: int = 3, pontoon_width: float | None = None,
                    pontoon_height: float | None = None, heave_plate_diameter: float | None = None,
                    heave_plate_height: float | None = None, center_column_diameter: float | None = None,
                    braces=(), repeat_braces: bool = False, panel_size: float | None = None,
                    name: str = "semisubmersible") -> cpt.Mesh:
    """Immersed hull of a column-stabilised semi-submersible.

    Outer columns (vertical cylinders from the keel, or the heave-plate top, to
    the waterline) stand on a circle of radius ``column_spacing / (2 sin(pi/n))``
    so that neighbouring columns are ``column_spacing`` apart centre to centre;
    column 0 is on the ``-x`` axis, the others follow counter-clockwise.
    Optional heave plates are cylinders of ``heave_plate_diameter`` and
    ``heave_plate_height`` at the keel of each outer column; optional pontoons
    are rectangular boxes (``pontoon_width`` x ``pontoon_height``) at the keel
    joining neighbouring outer columns centre to centre; an optional centre
    column sits on the vertical axis.  Example, case D (floating wind, 65 m
    depth): ``semisubmersible(13.0, 60.0, 18.0, pontoon_width=14.0,
    pontoon_height=3.5, heave_plate_diameter=20.0, heave_plate_height=3.5)``.

    Panels inside the union of the members, and internal interfaces, are
    removed, and the panels crossing an intersection line are cut on it
    (:func:`moorsim.hydro.panel_union.union_panels`): the surface is closed, so the
    volume is that of the members as panelled (columns and plates are
    ``n``-gon prisms, inscribed in their circles) at any panel size.

    Parameters
    ----------
    column_diameter, column_spacing, draft : float
        Outer column diameter, centre-to-centre spacing of neighbouring outer
        columns, and draft to the keel (m).
    n_columns : int
        Number of outer columns (>= 3).
    pontoon_width, pontoon_height : float, optional
        Pontoon cross-section (m); both or neither.
    heave_plate_diameter, heave_plate_height : float, optional
        Heave plate size (m); both or neither.
    center_column_diameter : float, optional
        Diameter of a central column (m).
    braces : sequence of (start, end, diameter)
        Circular members: end points ``[x, y, z]`` (m, body coordinates) and diameter (m).
    repeat_braces : bool
        Repeat every brace at each outer column: ``n_columns`` copies rotated about z by
        ``360 / n_columns`` deg (give the braces of one sector). The mesh keeps the hull's
        mirror symmetry if the braces (with their copies) are their own mirror image.
    panel_size : float, optional
        Target panel edge length (m); default ``overall size / 16``.
    name : str
        Mesh name.
    """
    D, S, T = _positive("column_diameter", column_diameter), _positive("column_spacing", column_spacing), \
        _positive("draft", draft)
    if int(n_columns) != n_columns or n_columns < 3:
        raise GeometryError(f"n_columns must be an integer >= 3, got {n_columns!r}")
    n = int(n_columns)
    if (pontoon_width is None) != (pontoon_height is None):
        raise GeometryError("give both pontoon_width and pontoon_height, or neither")
    if (heave_plate_diameter is None) != (heave_plate_height is None):
        raise GeometryError("give both heave_plate_diameter and heave_plate_height, or neither")
    radius = S / (2.0 * np.sin(np.pi / n))
    if S <= D:
        raise GeometryError(f"column_spacing {S} m must exceed column_diameter {D} m")
    angles = np.pi + 2.0 * np.pi * np.arange(n) / n
    centres = radius * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    prims: list = []
    z_col_bottom = -T
    h = _panel_size(panel_size, 2.0 * radius + max(D, heave_plate_diameter or 0.0))
    # same number of panels around columns and plates, so that their edges meet
    n_theta = n_divisions(np.pi * max(D, heave_plate_diameter or 0.0), h, minimum=8)
    if heave_plate_diameter is not None:
        Dp, hp = _positive("heave_plate_diameter", heave_plate_diameter), _positive("heave_plate_height",
                                                                                   heave_plate_height)
        if hp >= T:
            raise GeometryError(f"heave_plate_height {hp} m must be smaller than the draft {T} m")
        if Dp <= D:
            raise GeometryError(f"heave_plate_diameter {Dp} m must exceed column_diameter {D} m")
        # the plate's top is an annulus whose inner edge is the column's foot circle
        prims += [VerticalCylinder(x, y, Dp / 2, -T, -T + hp, top_cap=True, top_hole_radius=D / 2,
                                   n_theta=n_theta)
                  for x, y in centres]
        z_col_bottom = -T + hp
    prims += [VerticalCylinder(x, y, D / 2, z_col_bottom, 0.0, bottom_cap=heave_plate_diameter is None,
                               n_theta=n_theta)
              for x, y in centres]
    if center_column_diameter is not None:
        Dc = _positive("center_column_diameter", center_column_diameter)
        prims.append(VerticalCylinder(0.0, 0.0, Dc / 2, -T, 0.0))
    if pontoon_width is not None:
        w, hpt = _positive("pontoon_width", pontoon_width), _positive("pontoon_height", pontoon_height)
        if hpt >= T:
            raise GeometryError(f"pontoon_height {hpt} m must be smaller than the draft {T} m")
        for k in range(n):
            a, b = centres[k], centres[(k + 1) % n]
            mid, d = 0.5 * (a + b), b - a
            prims.append(Box(center=(mid[0], mid[1], -T + hpt / 2), length=float(np.hypot(*d)), width=w,
                             height=hpt, heading=float(np.arctan2(d[1], d[0]))))
    members = _brace_members(braces)
    if repeat_braces:
        members = [_rotated(m, 2.0 * np.pi * k / n) for k in range(n) for m in members]
    prims += [m for m in members if m.is_immersed()]
    quads = union_panels(prims, h)
    mesh = mesh_from_panels(quads, name)
    # The hull is symmetric about y = 0 (column 0 on -x), and about x = 0 for an even number of
    # columns, but the union's panels need not be: panel the y < 0 (x < 0) side as the mirror
    # image of the other, so that the BEM solve can use the symmetry (with_symmetries). Braces
    # keep a plane only if their set is its own mirror image in it.
    planes = [p for p in (["xOz", "yOz"] if n % 2 == 0 else ["xOz"]) if _mirror_invariant(members, p)]
    if not planes:
        return mesh
    sym = with_symmetries(mesh, like="+".join(planes))
    return cpt.Mesh(merged_like_symmetric(sym).vertices, merged_like_symmetric(sym).faces, name=name,
                    auto_clean=False, auto_check=False)


def _brace_members(braces) -> list[CircularMember]:
    """:class:`CircularMember` s of ``(start, end, diameter)`` braces (m), checked."""
    members = []
    for k, brace in enumerate(braces):
        try:
            start, end, diameter = brace
            a, b = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        except (TypeError, ValueError) as exc:
            raise GeometryError(f"braces[{k}] = {brace!r}: expected (start [x, y, z], end [x, y, z], diameter), "
                                "m") from exc
        if a.shape != (3,) or b.shape != (3,) or not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise GeometryError(f"braces[{k}]: start {start!r} and end {end!r} must be finite [x, y, z] points (m)")
        d = _positive(f"braces[{k}].diameter", diameter)
        length = float(np.linalg.norm(b - a))
        if length <= 1e-9 * max(d, 1.0):
            raise GeometryError(f"braces[{k}]: start and end coincide at {a.tolist()} m (a brace needs a length)")
        members.append(CircularMember(tuple(a), tuple(b), d / 2))
    return members


def _rotated(member: CircularMember, angle: float) -> CircularMember:
    """``member`` rotated about the z axis by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)

    def turn(p):
        return (c * p[0] - s * p[1], s * p[0] + c * p[1], p[2])

    return CircularMember(turn(member.start), turn(member.end), member.radius)


def _mirror_invariant(members: list[CircularMember], plane: str) -> bool:
    """Whether the set of braces is its own mirror image in ``plane`` ("xOz": y -> -y, "yOz": x -> -x).

    Each brace's image must be a brace of the set (either way round, same radius) to within
    1e-9 of the braces' extent: the round-off of :func:`_rotated`, not a rounding of the input.
    """
    if not members:
        return True
    axis = {"xOz": 1, "yOz": 0}[plane]
    ends = np.array([[m.start, m.end] for m in members], dtype=float)  # (m, 2, 3)
    radii = np.array([m.radius for m in members])
    tol = 1e-9 * max(1.0, float(np.abs(ends).max()))
    image = ends.copy()
    image[..., axis] *= -1.0
    for k in range(len(members)):
        gap = np.minimum(np.abs(ends - image[k]).max(axis=(1, 2)), np.abs(ends - image[k, ::-1]).max(axis=(1, 2)))
        if not np.any((gap <= tol) & (np.abs(radii - radii[k]) <= tol)):
            return False
    return True


def vertical_cylinder(radius: float, draft: float, *, panel_size: float | None = None,
                      name: str = "vertical_cylinder") -> cpt.Mesh:
    """Immersed part of a truncated vertical circular cylinder (m), axis on z."""
    r, T = _positive("radius", radius), _positive("draft", draft)
    cyl = VerticalCylinder(0.0, 0.0, r, -T, 0.0)
    return mesh_from_panels(cyl.panels(_panel_size(panel_size, 2 * r)), name)


def spar(profile, *, panel_size: float | None = None, name: str = "spar") -> cpt.Mesh:
    """Immersed hull of revolution about the z axis (a spar), from its profile (m).

    ``profile`` lists ``(radius, z)`` points from the waterline (first point,
    ``z = 0``) down to the keel (last point); consecutive points are joined by
    straight generators, so a constant radius is a cylinder, a changing one a
    cone frustum (taper) and two points at the same ``z`` a horizontal annulus
    (a step, or the top and bottom of a heave plate). The keel is closed by a
    disk. Example, the OC3-Hywind spar (Jonkman 2010, NREL/TP-500-47535): 6.5 m
    diameter to 4 m below the waterline, tapered to 9.4 m at 12 m, 9.4 m to the
    120 m keel: ``spar([(3.25, 0), (3.25, -4), (4.7, -12), (4.7, -120)])``.

    Parameters
    ----------
    profile : sequence of (float, float)
        ``(radius, z)`` points (m): radius > 0, z = 0 first, z never increasing,
        the last point deeper than the first.
    panel_size : float, optional
        Target panel edge length (m); default ``2 * largest radius / 16``.
    name : str
        Mesh name.
    """
    pts = np.asarray(profile, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
        raise GeometryError(f"spar profile: expected a list of at least two (radius, z) points, got {profile!r}")
    if not np.all(np.isfinite(pts)) or np.any(pts[:, 0] <= 0.0):
        raise GeometryError(f"spar profile: every radius must be a positive length in m, got {pts[:, 0].tolist()}")
    if pts[0, 1] != 0.0:
        raise GeometryError(f"spar profile: the first point must be on the waterline (z = 0), got z = {pts[0, 1]}")
    if np.any(np.diff(pts[:, 1]) > 0.0) or pts[-1, 1] >= 0.0:
        raise GeometryError(f"spar profile: z must not increase from the waterline down to a keel below it, "
                            f"got {pts[:, 1].tolist()}")
    h = _panel_size(panel_size, 2.0 * float(pts[:, 0].max()))
    # the generator from the keel centre up to the waterline: (0, z_keel), the keel disk's
    # rim, then the profile upwards; along it the panels are at most h long
    gen = np.vstack([[0.0, pts[-1, 1]], pts[::-1]])
    rz = [gen[:1]]
    for a, b in zip(gen[:-1], gen[1:]):
        n = n_divisions(float(np.hypot(*(b - a))), h) if np.any(b != a) else 0
        if n:
            rz.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    rz = np.vstack(rz)
    n_theta = n_divisions(2.0 * np.pi * float(pts[:, 0].max()), h, minimum=8)
    n_theta += n_theta % 2  # even: symmetric about y = 0
    theta = np.linspace(0.0, 2.0 * np.pi, n_theta + 1)
    tt, rr = np.meshgrid(theta, rz[:, 0], indexing="ij")
    _, zz = np.meshgrid(theta, rz[:, 1], indexing="ij")
    grid = np.stack([rr * np.cos(tt), rr * np.sin(tt), zz], axis=-1)
    # (theta, s) with s rising from the keel centre: normals point out of the body, as in
    # VerticalCylinder (down on the keel, outward on the wall)
    return mesh_from_panels(drop_degenerate(grid_quads(grid)), name)


def hemisphere(radius: float, *, panel_size: float | None = None, name: str = "hemisphere") -> cpt.Mesh:
    """Immersed half of a sphere of ``radius`` (m) centred on the waterline (Hulme's body).

    Panelled with Capytaine's sphere generator (meridian/parallel grid) and
    clipped at ``z = 0``.
    """
    r = _positive("radius", radius)
    h = _panel_size(panel_size, 2 * r)
    n = 2 * int(np.ceil(np.pi * r / h))  # panels along a full meridian circle
    mesh = cpt.mesh_sphere(radius=r, resolution=(n, n), name=name).immersed_part()
    return cpt.Mesh(mesh.vertices, mesh.faces, name=name, auto_check=False)


def load_mesh(path: str | Path, file_format: str | None = None, *, name: str | None = None) -> cpt.Mesh:
    """Read a hull mesh file and keep its immersed part (``z <= 0``).

    Parameters
    ----------
    path : str or pathlib.Path
        Mesh file in any format Capytaine 3 reads (WAMIT ``.gdf``, Nemoh
        ``.dat``, HydroStar ``.hst``, HAMS ``.pnl``, ``.mar``, or through meshio
        ``.stl``/``.msh``/``.obj``/``.vtk``...).  Coordinates in m, z up, origin
        on the still waterline.
    file_format : str, optional
        Format name when the extension is ambiguous (Capytaine's names).
    name : str, optional
        Mesh name (default: file stem).
    """
    p = Path(path)
    if not p.is_file():
        raise GeometryError(f"mesh file {str(p)!r} does not exist")
    try:
        raw = cpt.load_mesh(str(p), file_format)
    except Exception as exc:  # Capytaine raises various types for unreadable files
        raise GeometryError(f"mesh file {str(p)!r} could not be read ({file_format=}): {exc}") from exc
    mesh = raw.merged().immersed_part()
    if mesh.nb_faces == 0:
        raise GeometryError(f"mesh file {str(p)!r} has no panel below the waterline z = 0 "
                            f"(z range {raw.vertices[:, 2].min():.3g} to {raw.vertices[:, 2].max():.3g} m)")
    return cpt.Mesh(mesh.vertices, mesh.faces, name=name or p.stem, auto_check=False)


def mesh_summary(mesh: cpt.Mesh) -> dict[str, float]:
    """Panel count and hydrostatic figures of an immersed hull mesh (SI units).

    Returns a dict with ``panels``, ``draft`` (m), ``volume`` (m^3),
    ``waterplane_area`` (m^2), ``wetted_area`` (m^2), ``max_panel_radius`` (m)
    and the centre of buoyancy ``xb``, ``yb``, ``zb`` (m).
    """
    cob = np.asarray(mesh.center_of_buoyancy, dtype=float)
    return {
        "panels": int(mesh.nb_faces),
        "draft": float(-mesh.vertices[:, 2].min()),
        "volume": float(mesh.volume),
        "waterplane_area": float(mesh.waterplane_area),
        "wetted_area": float(np.sum(mesh.faces_areas)),
        "max_panel_radius": float(np.max(mesh.faces_radiuses)),
        "xb": float(cob[0]), "yb": float(cob[1]), "zb": float(cob[2]),
    }
