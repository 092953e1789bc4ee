"""The OC4-DeepCwind semi-submersible as a case-file hull (issue 12, item 5).

References, not moorsim output:

- displacement 13 917 m^3: Robertson et al. (2014), "Definition of the Semisubmersible
  Floating System for Phase II of OC4", NREL/TP-5000-60601, table of platform properties
  (the same value is ``PtfmVol0`` of the OpenFAST r-test HydroDyn input below);
- the members: OpenFAST r-test, ``glue-codes/openfast/5MW_OC4Semi_WSt_WavesWN/
  NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat`` (member joints and diameters: main
  column 6.5 m from z = -20 m, offset columns 12 m from z = -14 m on a 28.868 m radius,
  base columns 24 m from -20 to -14 m, pontoons and cross braces 1.6 m), as written in
  ``tests/data/oc4_semi_hull.yaml`` (ends moved 2 m into the columns they join);
- the volume of the union of the *circular* members, computed here: columns in closed form,
  braces by a midpoint quadrature over each brace's cylinder that counts only the points
  outside the columns and outside the braces before it (the braces overlap one another at
  the main column);
- the mesh is made of inscribed polygons (``n`` panels around a member: the section is
  ``f_n = (n / 2 pi) sin(2 pi / n)`` times the circle's), so its volume lies between the
  circles' union and that less ``(1 - f_n)`` of every member's volume; more sharply, it is
  the union's volume with each member's part scaled by its ``f_n``, up to what the changed
  intersection lines move (here less than 1/10 of the polygon deficit);
- the waterplane: three offset columns, the main column and the three cross braces, whose
  section by z = 0 is the brace's polygon stretched by ``1 / |cos|`` of the brace's angle
  to the vertical.
"""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from moorsim.analysis.frequency_database import hull_mesh
from moorsim.case import load_case
from moorsim.case.hydro_section import Brace
from moorsim.cli import app
from moorsim.errors import CaseError
from moorsim.hydro.mesh_symmetry import symmetry_label, with_symmetries
from moorsim.hydro.meshes import semisubmersible

CASE = Path(__file__).resolve().parent / "data" / "oc4_semi_hull.yaml"
V_OC4 = 13917.0  # m^3, NREL/TP-5000-60601
R_OFFSET = 50.0 / np.sqrt(3.0)  # offset columns' radius (m): 50 m apart
D_MAIN, D_UP, D_BASE, H_BASE, T, D_BRACE = 6.5, 12.0, 24.0, 6.0, 20.0, 1.6


def _centres() -> np.ndarray:
    ang = np.pi + 2.0 * np.pi * np.arange(3) / 3.0
    return R_OFFSET * np.stack([np.cos(ang), np.sin(ang)], axis=1)


def _braces() -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The case file's braces, repeated at the three columns (rotations of 120 deg about z)."""
    hull = yaml.safe_load(CASE.read_text())["hydro"]["hull"]
    out = []
    for k in range(3):
        c, s = np.cos(2 * np.pi * k / 3), np.sin(2 * np.pi * k / 3)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        for b in hull["braces"]:
            out.append((rot @ np.array(b["from"], float), rot @ np.array(b["to"], float), float(b["diameter"])))
    return out


def _immersed(braces):
    return [b for b in braces if min(b[0][2], b[1][2]) - b[2] / 2 < 0.0]


def _in_columns(p: np.ndarray, shrink: float = 1.0, margin: float = 0.0) -> np.ndarray:
    """Points strictly inside a (circular) column, radii times ``shrink``, ``margin`` inwards (m)."""
    x, y, z = p.T
    inside = (np.hypot(x, y) < shrink * D_MAIN / 2 - margin) & (z > -T + margin) & (z < -margin)
    for cx, cy in _centres():
        r = np.hypot(x - cx, y - cy)
        inside |= (r < shrink * D_BASE / 2 - margin) & (z > -T + margin) & (z < -T + H_BASE - margin)
        inside |= (r < shrink * D_UP / 2 - margin) & (z > -T + H_BASE + margin) & (z < -margin)
    return inside


def _axis(a, b):
    length = float(np.linalg.norm(b - a))
    return (b - a) / length, length


def _in_brace(p, a, b, radius, margin=0.0):
    u, length = _axis(a, b)
    q = p - a
    s = q @ u
    rad = np.linalg.norm(q - s[:, None] * u, axis=1)
    return (rad < radius - margin) & (s > margin) & (s < length - margin) & (p[:, 2] < -margin)


def _column_volumes() -> dict[str, float]:
    return {"main": np.pi * (D_MAIN / 2) ** 2 * T, "base": 3 * np.pi * (D_BASE / 2) ** 2 * H_BASE,
            "upper": 3 * np.pi * (D_UP / 2) ** 2 * (T - H_BASE)}


def _brace_volumes_outside(n_r: int = 8, n_theta: int = 48, ds: float = 0.05) -> list[float]:
    """Volume (m^3) of each immersed brace outside the columns and the braces before it (quadrature)."""
    braces = _immersed(_braces())
    vols = []
    for k, (a, b, d) in enumerate(braces):
        u, length = _axis(a, b)
        e1 = np.cross(np.cross(u, [0.0, 0.0, 1.0]), u)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(u, e1)
        r = d / 2
        rr = (np.arange(n_r) + 0.5) / n_r * r
        tt = (np.arange(n_theta) + 0.5) / n_theta * 2 * np.pi
        ring = (rr[:, None, None] * (np.cos(tt)[None, :, None] * e1 + np.sin(tt)[None, :, None] * e2)).reshape(-1, 3)
        w = np.repeat(rr * (r / n_r) * (2 * np.pi / n_theta), n_theta)
        n_s = int(np.ceil(length / ds))
        s = (np.arange(n_s) + 0.5) * length / n_s
        p = (a + s[:, None, None] * u + ring[None]).reshape(-1, 3)
        keep = (p[:, 2] < 0.0) & ~_in_columns(p)
        for a2, b2, d2 in braces[:k]:
            keep &= ~_in_brace(p, a2, b2, d2 / 2)
        vols.append(float(np.tile(w, n_s)[keep].sum() * length / n_s))
    return vols


def _f(n: int) -> float:
    """Section of the inscribed ``n``-gon over the circle's."""
    return n / (2 * np.pi) * np.sin(2 * np.pi / n)


def _n_around(mesh, cx: float, cy: float, radius: float) -> int:
    """Panels around a vertical column: its waterline vertices on the circle (distinct angles)."""
    v = mesh.vertices
    on = (np.abs(v[:, 2]) < 1e-9) & (np.abs(np.hypot(v[:, 0] - cx, v[:, 1] - cy) - radius) < 1e-6)
    theta = np.mod(np.arctan2(v[on, 1] - cy, v[on, 0] - cx) + 1e-9, 2 * np.pi)
    return len(np.unique(np.round(theta, 6)))


def _mesh(panel_size: float):
    case = load_case(CASE)
    case.hydro.hull.panel_size = panel_size
    return hull_mesh(case.hydro, case.name)


def _volumes(mesh) -> np.ndarray:
    c, n, a = mesh.faces_centers, mesh.faces_normals, mesh.faces_areas
    return np.array([np.sum(c[:, k] * n[:, k] * a) for k in range(3)])


@pytest.fixture(scope="module")
def mesh2():
    return _mesh(2.0)


@pytest.fixture(scope="module")
def brace_outside():
    return _brace_volumes_outside()


def test_case_file_describes_the_oc4_members():
    hull = load_case(CASE).hydro.hull
    assert (hull.column_diameter, hull.column_spacing, hull.draft) == (D_UP, 50.0, T)
    assert (hull.heave_plate_diameter, hull.heave_plate_height, hull.center_column_diameter) == (D_BASE, H_BASE,
                                                                                                D_MAIN)
    braces = _braces()
    assert len(braces) == 15 and len(_immersed(braces)) == 9
    assert {d for _, _, d in braces} == {D_BRACE}


def test_circular_members_have_the_published_displacement(brace_outside):
    """The members as written (circles) displace the report's 13 917 m^3 (to 0.02 %)."""
    v_circle = sum(_column_volumes().values()) + sum(brace_outside)
    assert v_circle == pytest.approx(V_OC4, rel=2e-4)
    # the quadrature itself: a brace wholly outside the columns (the lower delta pontoon, 26 m
    # between the base columns' surfaces) has the cylinder's volume beyond them
    assert brace_outside[0] == pytest.approx(np.pi * 0.8**2 * 26.0, rel=2e-3)


def test_oc4_mesh_is_closed(mesh2):
    vol = _volumes(mesh2)
    assert np.ptp(vol) <= 1e-9 * vol.mean()
    # the braces are their own mirror image in y = 0, so the mesh keeps the hull's symmetry
    assert symmetry_label(with_symmetries(mesh2)) == "xOz"
    np.testing.assert_allclose((mesh2.faces_normals * mesh2.faces_areas[:, None]).sum(axis=0),
                               [0.0, 0.0, -mesh2.waterplane_area], atol=1e-9 * mesh2.waterplane_area)
    assert mesh2.vertices[:, 2].max() <= 1e-9


def test_oc4_mesh_has_no_panel_inside_another_member(mesh2):
    c = mesh2.faces_centers
    margin = 1e-6
    # strictly inside the incircle of a member's inscribed polygon: inside the member for sure
    inside = _in_columns(c, shrink=np.cos(np.pi / 8), margin=margin)
    for a, b, d in _immersed(_braces()):
        inside |= _in_brace(c, a, b, np.cos(np.pi / 8) * d / 2, margin=margin)
    assert not inside.any(), f"{inside.sum()} panel centres inside a member"


@pytest.mark.parametrize("panel_size", [2.0, pytest.param(1.0, marks=pytest.mark.slow)])
def test_oc4_displacement_is_the_circles_less_the_polygon_deficit(panel_size, brace_outside, mesh2):
    mesh = mesh2 if panel_size == 2.0 else _mesh(panel_size)
    vol = _volumes(mesh).mean()
    cx, cy = _centres()[0]
    n_col = _n_around(mesh, cx, cy, D_UP / 2)
    n_main = _n_around(mesh, 0.0, 0.0, D_MAIN / 2)
    # a brace has ceil(pi D / panel_size) panels around, at least 8: 8 for 1.6 m at 1-2 m panels
    n_brace = max(8, int(np.ceil(np.pi * D_BRACE / panel_size)))
    cols = _column_volumes()
    v_circle = sum(cols.values()) + sum(brace_outside)
    v_poly = _f(n_main) * cols["main"] + _f(n_col) * (cols["base"] + cols["upper"]) + _f(n_brace) * sum(brace_outside)
    full_braces = sum(np.pi * (d / 2) ** 2 * _axis(a, b)[1] * min(1.0, -min(a[2], b[2]) / abs(a[2] - b[2]))
                      if max(a[2], b[2]) > 0 else np.pi * (d / 2) ** 2 * _axis(a, b)[1]
                      for a, b, d in _immersed(_braces()))
    bound = (1 - _f(n_main)) * cols["main"] + (1 - _f(n_col)) * (cols["base"] + cols["upper"]) \
        + (1 - _f(n_brace)) * full_braces
    assert v_circle - bound <= vol <= v_circle
    assert abs(vol - v_poly) <= 0.1 * (v_circle - v_poly)
    # toward the report's value as the panels shrink: 0.9 % low at 2 m panels, 0.4 % at 1 m
    assert vol == pytest.approx(V_OC4, rel=0.01 if panel_size == 2.0 else 0.005)


def test_oc4_waterplane_is_the_columns_and_the_cross_braces(mesh2):
    cx, cy = _centres()[0]
    n_col, n_main = _n_around(mesh2, cx, cy, D_UP / 2), _n_around(mesh2, 0.0, 0.0, D_MAIN / 2)
    piercing = [(a, b, d) for a, b, d in _braces() if min(a[2], b[2]) < 0.0 < max(a[2], b[2])]
    assert len(piercing) == 3
    braces = sum(_f(8) * np.pi * (d / 2) ** 2 / abs(_axis(a, b)[0][2]) for a, b, d in piercing)
    expected = _f(n_col) * 3 * np.pi * (D_UP / 2) ** 2 + _f(n_main) * np.pi * (D_MAIN / 2) ** 2 + braces
    assert mesh2.waterplane_area == pytest.approx(expected, rel=1e-9)
    # on circles: 3 pi 6^2 + pi 3.25^2 + 3 pi 0.8^2 / cos(37.8 deg) = 380.1 m^2
    circles = 3 * np.pi * 36 + np.pi * 3.25**2 + sum(np.pi * 0.64 / abs(_axis(a, b)[0][2]) for a, b, _ in piercing)
    assert circles == pytest.approx(380.10, abs=0.01)


def test_mesh_only_cli_on_the_oc4_case(tmp_path):
    out = tmp_path / "oc4.vtu"
    res = CliRunner().invoke(app, ["hydro", str(CASE), "--mesh-out", str(out), "--mesh-only"])
    assert res.exit_code == 0, res.output
    # the console may wrap the line (its width depends on the tests run before in the process)
    assert out.is_file() and "displaced volume 13794" in " ".join(res.output.replace(",", "").split())


def _with(tmp_path, change) -> Path:
    data = yaml.safe_load(CASE.read_text())
    change(data["hydro"]["hull"])
    f = tmp_path / "case.yaml"
    f.write_text(yaml.safe_dump(data))
    return f


@pytest.mark.parametrize("change, message", [
    (lambda h: h["braces"][1].update(to=[0.0, 0.0, -17.0]),
     "hydro.hull.braces[1].to = [0.0, 0.0, -17.0]: must differ from 'from'"),
    (lambda h: h["braces"][2].update(diameter=0.0), "hydro.hull.braces[2].diameter = 0.0: must be > 0"),
    (lambda h: h["braces"][2].update(diameter=-1.6), "hydro.hull.braces[2].diameter = -1.6: must be > 0"),
    (lambda h: h["braces"][0].update({"from": [1.0, 2.0]}), "hydro.hull.braces[0].from = [1.0, 2.0]: expected"),
    (lambda h: h["braces"][0].pop("to"), "hydro.hull.braces[0].to: required field is missing"),
])
def test_bad_braces_are_named(tmp_path, change, message):
    with pytest.raises(CaseError, match=None) as err:
        load_case(_with(tmp_path, change))
    assert message in str(err.value)


def test_a_dry_brace_adds_nothing_and_an_asymmetric_one_is_still_closed(tmp_path):
    """Braces above the waterline leave the mesh as it is; a lone, asymmetric brace is united too."""
    base = load_case(CASE)
    base.hydro.hull.panel_size = 4.0
    dry = copy.deepcopy(base)
    dry.hydro.hull.braces = [b for b in dry.hydro.hull.braces if min(b.start[2], b.end[2]) < 0.0]
    m_all, m_wet = hull_mesh(base.hydro, "a"), hull_mesh(dry.hydro, "b")
    np.testing.assert_array_equal(m_all.vertices[m_all.faces], m_wet.vertices[m_wet.faces])
    lone = copy.deepcopy(dry)
    lone.hydro.hull.repeat_braces = False
    a, b, _ = _braces()[5]  # the lower pontoon between columns 2 and 0, on the y > 0 side only
    lone.hydro.hull.braces = [Brace(start=a.tolist(), end=b.tolist(), diameter=D_BRACE)]
    mesh = hull_mesh(lone.hydro, "c")
    assert symmetry_label(with_symmetries(mesh)) == "none"
    vol = _volumes(mesh)
    assert np.ptp(vol) <= 1e-9 * vol.mean()
    mid, image = 0.5 * (a + b), 0.5 * (a + b) * [1.0, -1.0, 1.0]
    near = lambda p: np.linalg.norm(mesh.faces_centers - p, axis=1).min()  # noqa: E731
    assert near(mid) < 2.5 < near(image)  # the pontoon is there, its mirror image is not
    no_brace = copy.deepcopy(lone)
    no_brace.hydro.hull.braces = []
    # the pontoon, an octagon (8 panels around at 4 m panels), between the two base columns'
    # n-gon faces it meets (flat faces, so the cut volume is the section times the axis length
    # between them): the axis leaves each column's centre at angle phi, the face there has its
    # normal at the nearest of the angles (k + 1/2) 2 pi / n and is R cos(pi / n) from the centre
    n = _n_around(mesh, *_centres()[0], D_UP / 2)
    length = 50.0
    for c_from, c_to in ((_centres()[0], _centres()[2]), (_centres()[2], _centres()[0])):
        phi = np.arctan2(*(c_to - c_from)[::-1])
        mids = (np.arange(n) + 0.5) * 2 * np.pi / n
        dphi = np.angle(np.exp(1j * (phi - mids)))
        length -= D_BASE / 2 * np.cos(np.pi / n) / np.cos(dphi[np.argmin(np.abs(dphi))])
    added = vol.mean() - _volumes(hull_mesh(no_brace.hydro, "d")).mean()
    assert added == pytest.approx(_f(8) * np.pi * 0.8**2 * length, rel=1e-3)


def test_braces_ending_on_column_surfaces_are_closed_too():
    """The r-test HydroDyn joints as they are (member ends on the circular columns' surfaces).

    Joints 18-23 (lower pontoons), 30-35 (lower Y pontoons), 36-41 (cross braces), m.
    """
    joints = {18: (4.04145, 19, -17), 19: (-18.4752, 6, -17), 20: (-18.4752, -6, -17), 21: (4.04145, -19, -17),
              22: (14.43375, -13, -17), 23: (14.43375, 13, -17), 30: (1.625, 2.815, -17),
              31: (8.43376, 14.6077, -17), 32: (-3.25, 0, -17), 33: (-16.87, 0, -17), 34: (1.625, -2.815, -17),
              35: (8.43376, -14.6077, -17), 36: (1.625, 2.815, -16.2), 37: (11.43376, 19.80385, 9.13),
              38: (-3.25, 0, -16.2), 39: (-22.87, 0, 9.13), 40: (1.625, -2.815, -16.2),
              41: (11.43376, -19.80385, 9.13)}
    pairs = [(18, 19), (20, 21), (22, 23), (30, 31), (32, 33), (34, 35), (36, 37), (38, 39), (40, 41)]
    mesh = semisubmersible(D_UP, 50.0, T, heave_plate_diameter=D_BASE, heave_plate_height=H_BASE,
                           center_column_diameter=D_MAIN, braces=[(joints[a], joints[b], D_BRACE) for a, b in pairs],
                           panel_size=4.0)
    vol = _volumes(mesh)
    assert np.ptp(vol) <= 1e-9 * vol.mean()
    # within 0.1 % of the case file's hull (ends 2 m into the columns) at the same panels
    assert vol.mean() == pytest.approx(_volumes(_mesh(4.0)).mean(), rel=1e-3)
