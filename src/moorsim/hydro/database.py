"""Hydrodynamic database of a floater: compute (with an on-disk cache), save, load.

A database is the ``xarray.Dataset`` described in :mod:`moorsim.hydro.layout`.
On disk it is a netCDF-4 file (h5netcdf engine) in which each complex
variable ``v`` is stored as the two real variables ``v_re`` and ``v_im`` (plain
netCDF has no complex type; this round-trips exactly and stays readable by
any netCDF tool).

:func:`compute_database` hashes everything that determines the result (mesh
vertices and panels, frequencies, headings, rho, g, depth, reference point,
mass properties, lid and drift options, the layout version and the Capytaine
version) and stores the result as ``<cache_dir>/<name>-<hash>.nc``; a later
call with the same inputs loads that file instead of running the BEM again.
The cache folder is ``cache_dir``, else ``$MOORSIM_CACHE_DIR``, else
``~/.cache/moorsim/hydro``.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
from pathlib import Path
from typing import Any, Sequence

import capytaine as cpt
import numpy as np
import xarray as xr

from moorsim.conventions import SEAWATER_DENSITY, STANDARD_GRAVITY
from moorsim.errors import CaseError
import moorsim.hydro.bem as bem  # the module (tests patch its run_bem), not the package's namespace
from moorsim.hydro.layout import COMPLEX_VARIABLES, LAYOUT_VERSION
from moorsim.hydro.mesh_symmetry import symmetry_label, with_symmetries
from moorsim.hydro.meshes import mesh_summary


def default_cache_dir() -> Path:
    """Cache folder: ``$MOORSIM_CACHE_DIR`` or ``~/.cache/moorsim/hydro``."""
    env = os.environ.get("MOORSIM_CACHE_DIR")
    return Path(env) if env else Path.home() / ".cache" / "moorsim" / "hydro"


def save_database(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a hydrodynamic database to a netCDF-4 file (complex split into re/im).

    Parameters
    ----------
    ds : xarray.Dataset
        Database (layout of :mod:`moorsim.hydro.layout`).
    path : str or pathlib.Path
        Output file (``.nc``); parent folders are created.

    Returns
    -------
    pathlib.Path
        The path written.
    """
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    out = ds.copy()
    for name in list(out.data_vars):
        if np.iscomplexobj(out[name].values):
            da = out[name]
            out[f"{name}_re"] = da.real.assign_attrs(da.attrs, complex_part="real")
            out[f"{name}_im"] = da.imag.assign_attrs(da.attrs, complex_part="imag")
            out = out.drop_vars(name)
    # netCDF attributes cannot be booleans or None
    out.attrs = {k: (int(v) if isinstance(v, bool) else v) for k, v in out.attrs.items() if v is not None}
    tmp = p.with_name(p.name + ".part")
    out.to_netcdf(tmp, engine="h5netcdf")
    tmp.replace(p)  # atomic: a crash never leaves a half-written cache file
    return p


def load_database(path: str | Path) -> xr.Dataset:
    """Read a database written by :func:`save_database` (complex variables merged back).

    Raises
    ------
    CaseError
        If the file does not exist or is not a moorsim hydrodynamic database.
    """
    p = Path(path)
    if not p.is_file():
        raise CaseError(f"hydro database file {str(p)!r} does not exist")
    with xr.open_dataset(p, engine="h5netcdf") as f:
        ds = f.load()
    if "moorsim_hydro_layout" not in ds.attrs:
        raise CaseError(f"{str(p)!r} is not a moorsim hydro database (no 'moorsim_hydro_layout' attribute)")
    for name in [v[:-3] for v in list(ds.data_vars) if v.endswith("_re")]:
        if f"{name}_im" in ds:
            re_, im_ = ds[f"{name}_re"], ds[f"{name}_im"]
            attrs = {k: v for k, v in re_.attrs.items() if k != "complex_part"}
            ds[name] = (re_ + 1j * im_).assign_attrs(attrs)
            ds = ds.drop_vars([f"{name}_re", f"{name}_im"])
    for name in COMPLEX_VARIABLES:
        if name not in ds:
            raise CaseError(f"hydro database {str(p)!r} lacks the complex variable {name!r}")
    if "reference_point" in ds.attrs:
        ds.attrs["reference_point"] = np.asarray(ds.attrs["reference_point"], dtype=float).reshape(3)
    return ds


def _canonical(value: Any) -> Any:
    if value is None:
        return None
    arr = np.asarray(value, dtype=float)
    return [float(repr_) for repr_ in arr.ravel()] + [list(arr.shape)]


def cache_key(mesh: cpt.Mesh, inputs: dict[str, Any]) -> str:
    """SHA-256 of the mesh geometry and of every input that changes the database."""
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(np.round(mesh.vertices, 9), dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    payload = {k: (_canonical(v) if not isinstance(v, (str, bool, int)) else v) for k, v in sorted(inputs.items())}
    payload["layout"] = LAYOUT_VERSION
    payload["capytaine"] = cpt.__version__
    h.update(json.dumps(payload, sort_keys=True).encode())
    return h.hexdigest()


def compute_database(mesh: cpt.Mesh, omega: Sequence[float], headings_deg: Sequence[float], *,
                     rho: float = SEAWATER_DENSITY, g: float = STANDARD_GRAVITY, water_depth: float = np.inf,
                     reference_point: Sequence[float] = (0.0, 0.0, 0.0), mass: float | None = None,
                     center_of_gravity: Sequence[float] | None = None,
                     radii_of_gyration: Sequence[float] | None = None, inertia_cog: np.ndarray | None = None,
                     lid: bool = True, infinite_frequency: bool = True, mean_drift: bool = True,
                     n_theta: int = 120, name: str | None = None, cache: bool = True,
                     cache_dir: str | Path | None = None, progress: bool = True,
                     symmetry: bool = True) -> xr.Dataset:
    """Hydrodynamic database of a floater, from the cache if it was computed before.

    Parameters are those of :func:`moorsim.hydro.bem.run_bem`, plus:

    cache : bool
        Look up and store the result in the cache folder.
    cache_dir : str or pathlib.Path, optional
        Cache folder (default :func:`default_cache_dir`).
    symmetry : bool
        Let the solve exploit the hull's planes of symmetry (:func:`moorsim.hydro.bem.make_body`).
        The planes are part of the cache key (the panels they cross are cut on them, a
        different mesh from a database made before), and so is this switch.

    Returns
    -------
    xarray.Dataset
        The database; ``attrs['cache_key']`` is the input hash,
        ``attrs['cache_file']`` the file it is stored in and ``attrs['mesh_summary_*']``
        the mesh's :func:`~moorsim.hydro.meshes.mesh_summary`.
    """
    inputs = dict(omega=np.sort(np.asarray(omega, dtype=float)), headings_deg=np.asarray(headings_deg, float),
                  rho=rho, g=g, water_depth=water_depth, reference_point=reference_point, mass=mass,
                  center_of_gravity=center_of_gravity, radii_of_gyration=radii_of_gyration,
                  inertia_cog=inertia_cog, lid=bool(lid), infinite_frequency=bool(infinite_frequency),
                  mean_drift=bool(mean_drift), n_theta=int(n_theta), green_function=bem.GREEN_FUNCTION,
                  # the panels solved: cut where the hull's planes of symmetry cross them
                  symmetry=symmetry_label(with_symmetries(mesh)), symmetric_solve=bool(symmetry))
    label = name or mesh.name or "hull"
    key = cache_key(mesh, inputs)
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", label)
    path = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    file = path / f"{safe}-{key[:20]}.nc"
    if cache and file.is_file():
        ds = load_database(file)
        if ds.attrs.get("cache_key") == key:
            return ds
    ds = bem.run_bem(mesh, omega, headings_deg, rho=rho, g=g, water_depth=water_depth,
                     reference_point=reference_point, mass=mass, center_of_gravity=center_of_gravity,
                     radii_of_gyration=radii_of_gyration, inertia_cog=inertia_cog, lid=lid,
                     infinite_frequency=infinite_frequency, mean_drift=mean_drift, n_theta=n_theta,
                     progress=progress, name=label, symmetry=symmetry)
    ds.attrs["cache_key"] = key
    # the mesh's hydrostatic summary goes into the file: a later run that loads it does not
    # recompute it (0.7 s through Capytaine's mesh properties on the semi's 2.5 m panels)
    for k, v in mesh_summary(mesh).items():
        ds.attrs[f"mesh_summary_{k}"] = v
    if cache:
        ds.attrs["cache_file"] = str(file)
        save_database(ds, file)
    return ds
