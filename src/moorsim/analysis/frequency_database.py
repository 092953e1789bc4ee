"""The hydrodynamic database of a case's body: mesh and run the BEM (cached), or load a file.

:func:`case_database` is what ``moorsim hydro CASE`` calls. The database is in
body axes about the body reference point (the body-frame origin, on the still
waterline), with the case's mass, centre of gravity and radii of gyration.
"""
from __future__ import annotations

import time
from pathlib import Path

import capytaine as cpt
import numpy as np
import xarray as xr

from ..case.hydro_section import Hydro
from ..case.schema import Case
from ..errors import CaseError
from ..hydro import (
    box_barge,
    compute_database,
    load_database,
    load_mesh,
    mesh_summary,
    multihull,
    read_wamit,
    semisubmersible,
    ship_hull,
    spar,
)

__all__ = ["case_database", "hull_mesh"]

def _resolve(path: str, base_dir: str | Path | None) -> Path:
    p = Path(path).expanduser()
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    return p


def hull_mesh(hydro: Hydro, name: str, base_dir: str | Path | None = None) -> cpt.Mesh:
    """Immersed hull mesh (body coordinates, m) of the ``hydro.hull`` description."""
    h = hydro.hull
    if h is None:
        raise CaseError("hydro.hull: not given (the database comes from a file)")
    ps = h.panel_size
    if h.type == "box":
        mesh = box_barge(h.length, h.breadth, h.draft, panel_size=ps, name=name)
    elif h.type == "ship":
        mesh = ship_hull(h.lpp, h.breadth, h.draft, h.block_coefficient,
                         waterplane_coefficient=h.waterplane_coefficient, panel_size=ps, name=name)
    elif h.type == "multihull":
        mesh = multihull(h.n_hulls, h.hull_width, h.spacing, h.length, h.draft,
                         block_coefficient=h.block_coefficient, waterplane_coefficient=h.waterplane_coefficient,
                         form=h.form, panel_size=ps, name=name)
    elif h.type == "semisubmersible":
        mesh = semisubmersible(h.column_diameter, h.column_spacing, h.draft, n_columns=h.n_columns,
                               pontoon_width=h.pontoon_width, pontoon_height=h.pontoon_height,
                               heave_plate_diameter=h.heave_plate_diameter, heave_plate_height=h.heave_plate_height,
                               center_column_diameter=h.center_column_diameter, braces=h.brace_tuples(),
                               repeat_braces=h.repeat_braces, panel_size=ps, name=name)
    elif h.type == "spar":
        mesh = spar(h.profile_points(), panel_size=ps, name=name)
    else:  # mesh file
        mesh = load_mesh(_resolve(h.file, base_dir), h.format, name=name)
    dx, dy = h.position
    if dx != 0.0 or dy != 0.0:
        mesh = mesh.translated((dx, dy, 0.0), name=name)
    return mesh


def case_database(case: Case, base_dir: str | Path | None = None, progress: bool = True,
                  cache: bool = True) -> xr.Dataset:
    """Hydrodynamic database of the case's body (from the cache when computed before).

    Parameters
    ----------
    case : Case
        With a ``body`` and a ``hydro`` section.
    base_dir : str or Path, optional
        Folder relative paths of the hydro section are taken from (default: the working folder).
    progress : bool
        Show the BEM progress bar.
    cache : bool
        Use the BEM cache (``hydro.cache_dir``, else the default cache folder).

    Returns
    -------
    xarray.Dataset
        The database (:mod:`moorsim.hydro.layout`); ``mass_matrix`` is always the
        case body's; ``attrs['source']`` says where it came from and, for a BEM run,
        ``attrs['mesh_panels']``, ``attrs['bem_wall_time_s']`` (0 when cached) and
        ``attrs['mesh_summary_*']``.
    """
    if case.body is None or case.hydro is None:
        raise CaseError("hydro: the case needs a 'body' and a 'hydro' section")
    hydro, body, water = case.hydro, case.body, case.water
    if body.mass is None:
        raise CaseError("body.mass: needed for the hydrodynamic database")
    z0 = body.initial_position.heave
    t0 = time.perf_counter()
    if hydro.hull is not None:
        mesh = hull_mesh(hydro, case.name, base_dir)
        draft = float(-mesh.vertices[:, 2].min())
        if abs(z0) > 1e-3 * max(draft, 1.0):
            raise CaseError(f"body.initial_position.heave = {z0} m: the hull mesh has its waterline at the body "
                            "origin, so the origin must be on the still waterline (heave 0)")
        db = compute_database(
            mesh, hydro.omega_values(), hydro.headings_deg, rho=water.density, g=water.gravity,
            water_depth=water.depth, reference_point=(0.0, 0.0, 0.0), mass=body.mass,
            center_of_gravity=body.cog, radii_of_gyration=body.radii_of_gyration,
            inertia_cog=None if body.inertia is None else np.diag(body.inertia),
            lid=hydro.lid, mean_drift=hydro.mean_drift, name=case.name, cache=cache,
            cache_dir=None if hydro.cache_dir is None else _resolve(hydro.cache_dir, base_dir), progress=progress)
        wall = time.perf_counter() - t0
        db.attrs["source"] = f"capytaine BEM of hull {hydro.hull.type!r}"
        if "mesh_summary_panels" not in db.attrs:  # a cache file written before the summary was stored in it
            for k, v in mesh_summary(mesh).items():
                db.attrs[f"mesh_summary_{k}"] = v
        # compute_database stores the BEM time of the run that made the file: say if this call used the cache
        db.attrs["loaded_from_cache"] = int(wall < 0.5 * float(db.attrs.get("bem_wall_time_s", 0.0)))
    elif hydro.database is not None:
        db = load_database(_resolve(hydro.database, base_dir))
        db.attrs["source"] = f"database file {hydro.database}"
    else:
        db = read_wamit(_resolve(hydro.wamit, base_dir), rho=water.density, g=water.gravity, ulen=hydro.wamit_ulen,
                        water_depth=water.depth)
        db.attrs["source"] = f"WAMIT files {hydro.wamit}"
    ref = np.asarray(db.attrs.get("reference_point", np.zeros(3)), dtype=float).reshape(3)
    if np.max(np.abs(ref)) > 1e-6:
        raise CaseError(f"hydro: the database reference point is {ref.tolist()} m; expected the body reference point "
                        "[0, 0, 0] (body coordinates)")
    mm = body.mass_matrix()
    if "mass_matrix" in db:
        db["mass_matrix"] = (db["mass_matrix"].dims, mm, db["mass_matrix"].attrs)
    else:
        db["mass_matrix"] = (("influenced_dof", "radiating_dof"), mm, {"units": "kg | kg m | kg m^2"})
    return db
