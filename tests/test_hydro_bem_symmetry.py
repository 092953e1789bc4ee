"""BEM with Capytaine's reflection-symmetric meshes: same panels, same coefficients, other cache key.

The symmetric solve (half or quarter of the influence matrices, block-circulant LU) must
give the coefficients of a plain solve of the same panels to round-off (checked at 1e-6
of each quantity's largest value; 1e-5 for the finite-depth infinite-frequency added mass,
whose Green function Capytaine fits afresh at each call); the symmetric mesh must be the
same surface (volume, wetted and waterplane areas: closed forms for the box); the cache key
must tell the symmetric mesh from the plain one. The speed-up is measured in
``benchmarks/bench_bem_symmetry.py`` (tests never time).
"""
from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from moorsim.hydro import database as dbm
from moorsim.hydro import meshes as M
from moorsim.hydro.bem import run_bem


def _merged(m):
    return m.merged() if hasattr(m, "half") else m


@pytest.mark.parametrize("panel_size", [None, 7.0])  # 7 m: odd panel counts, panels across both planes
def test_box_symmetric_mesh_is_the_same_surface(panel_size):
    L, B, T = 90.0, 30.0, 6.0
    mesh = M.box_barge(L, B, T, panel_size=panel_size)
    sym = M.with_symmetries(mesh)
    assert M.symmetry_label(sym) == "xOz+yOz"
    full = _merged(sym)
    assert full.volume == pytest.approx(L * B * T, rel=1e-12)
    assert float(np.sum(full.faces_areas)) == pytest.approx(L * B + 2 * T * (L + B), rel=1e-12)
    assert full.waterplane_area == pytest.approx(L * B, rel=1e-12)
    # a quarter is stored; panels a plane crosses are cut in two
    assert sym.half.half.nb_faces * 4 == sym.nb_faces >= mesh.nb_faces
    if panel_size is None:
        assert sym.nb_faces == mesh.nb_faces  # even grid: nothing cut


def test_hull_symmetries_found():
    semi = M.semisubmersible(13.0, 60.0, 18.0, pontoon_width=14.0, pontoon_height=3.5,
                             heave_plate_diameter=20.0, heave_plate_height=3.5)
    ship = M.ship_hull(200, 32, 12, 0.8, waterplane_coefficient=0.9)
    cases = {"xOz+yOz": [ship, M.multihull(5, 0.74, 2.80, 3.24, 0.12)],
             "xOz": [semi]}  # three columns: a mirror plane through column 0, none across
    for label, meshes in cases.items():
        for mesh in meshes:
            sym = M.with_symmetries(mesh)
            assert M.symmetry_label(sym) == label, mesh.name
            full = M.merged_like_symmetric(sym)
            # the same corners (and points on the planes where panels were cut)
            size = float(np.ptp(mesh.vertices, axis=0).max())
            from scipy.spatial import cKDTree

            d, _ = cKDTree(mesh.vertices).query(full.vertices)
            on_plane = np.min(np.abs(full.vertices[:, :2]), axis=1) <= 1e-9 * size
            assert np.all((d <= 1e-9 * size) | on_plane), mesh.name
            if mesh is not ship:  # flat panels: the same surface to round-off
                assert full.volume == pytest.approx(mesh.volume, rel=1e-12)
                assert float(np.sum(full.faces_areas)) == pytest.approx(float(np.sum(mesh.faces_areas)), rel=1e-9)


def test_asymmetric_hull_left_alone():
    mesh = M.box_barge(40.0, 10.0, 5.0).translated((3.0, 1.0, 0.0))
    assert M.with_symmetries(mesh) is mesh
    assert M.symmetry_label(mesh) == "none"


@pytest.mark.parametrize("hull", ["box", "ship", "semi"])
def test_symmetric_solve_gives_the_plain_solve_coefficients(hull):
    """Two planes (box with an odd grid: cut panels; Wigley-type ship: warped quads) and one
    plane (3-column semi)."""
    if hull == "box":
        mesh = M.box_barge(30.0, 12.0, 4.0, panel_size=2.7)
        kw = dict(water_depth=np.inf)
    elif hull == "ship":
        mesh = M.ship_hull(120.0, 20.0, 8.0, 0.75, waterplane_coefficient=0.85)
        kw = dict(water_depth=np.inf)
    else:
        mesh = M.semisubmersible(6.0, 30.0, 10.0, heave_plate_diameter=10.0, heave_plate_height=2.0,
                                 panel_size=2.5)
        kw = dict(water_depth=80.0)
    w = np.array([0.5, 0.9])
    runs = [run_bem(mesh, w, [0.0, 60.0], progress=False, symmetry=s, **kw) for s in (True, False)]
    assert runs[0].attrs["bem_symmetric_solve"] == 1 and runs[1].attrs["bem_symmetric_solve"] == 0
    assert runs[0].attrs["bem_symmetry"] == ("xOz" if hull == "semi" else "xOz+yOz")
    assert runs[0].attrs["bem_panels"] == runs[1].attrs["bem_panels"]
    for v in ("added_mass", "radiation_damping", "excitation", "added_mass_inf", "mean_drift",
              "hydrostatic_stiffness"):
        a, b = runs[0][v].values, runs[1][v].values
        scale = np.nanmax(np.abs(b))
        assert scale > 0.0
        # In finite depth Capytaine's infinite-frequency Green function comes from a Prony fit
        # that differs from call to call: the plain solve repeated gives added_mass_inf
        # 1.4e-7 to 4.1e-7 apart, the symmetric one 5.6e-8 to 1.4e-6 from it (six calls;
        # the 1e-6 bound failed once in CI), so that quantity is held at 1e-5.
        tol = 1e-5 if (v == "added_mass_inf" and np.isfinite(kw["water_depth"])) else 1e-6
        assert np.nanmax(np.abs(a - b)) <= tol * scale, v


def test_cache_key_tells_the_symmetric_mesh(monkeypatch):
    """The key changes with the switch, and with the mesh (a symmetric mesh cuts panels)."""
    monkeypatch.setattr(dbm.bem, "run_bem", lambda *a, **k: xr.Dataset())
    mesh = M.box_barge(30.0, 12.0, 4.0, panel_size=2.7)
    keys = {s: dbm.compute_database(mesh, [0.5], [0.0], cache=False, progress=False, symmetry=s).attrs["cache_key"]
            for s in (True, False)}
    assert keys[True] != keys[False]
    other = M.box_barge(30.0, 12.0, 4.0, panel_size=2.0)
    assert dbm.compute_database(other, [0.5], [0.0], cache=False, progress=False).attrs["cache_key"] != keys[True]
