"""The ``hydro:`` section of a case: where the floater's hydrodynamic database comes from.

Either a hull description that moorsim meshes and runs through Capytaine
(:mod:`moorsim.hydro`), or an existing database: a moorsim netCDF file or a
WAMIT output root. Plus the frequencies (rad/s) and headings (deg) of the BEM
run, and the extra damping that potential flow does not give (viscous roll
damping, hull drag in slow drift).

Example (YAML)::

    hydro:
      hull: {type: ship, lpp: 310.0, breadth: 47.17, draft: 18.9, block_coefficient: 0.842,
             waterplane_coefficient: 0.90, position: [-84.62, 0.0], panel_size: 12.0}
      omega: {min: 0.1, max: 1.5, n: 29}
      headings_deg: [180.0]
      linear_damping: [0, 0, 0, 2.0e9, 0, 0]      # diagonal, or a 6x6 matrix
      quadratic_damping: [1.0e6, 1.0e6, 0, 0, 0, 1.0e11]

Hull coordinates are body coordinates (x forward, y to port, z up) with the
origin on the still waterline: the body reference point of the case must be
on the waterline at the initial position (checked when the database is built).
``position`` moves the generated hull in the body frame (e.g. a turret-moored
ship whose reference point is the turret).

Relative paths (mesh file, database, WAMIT root, cache folder) start from the
case file's folder when run from the command line (``base_dir`` of
:func:`moorsim.analysis.frequency_database.case_database`), else from the
working folder (a Case knows nothing of the file it came from).
"""
from __future__ import annotations

from typing import Annotated, Literal, Optional, Union

import numpy as np
from pydantic import ConfigDict, Field, field_validator, model_validator

from moorsim.case.model_base import NO_VALUE, CaseModel, PositiveFloat, Vec3, problems_error

__all__ = [
    "BoxHull",
    "Brace",
    "FrequencyRange",
    "Hydro",
    "HullConfig",
    "MeshConvergence",
    "MeshFileHull",
    "MultihullHull",
    "SemisubmersibleHull",
    "ShipHull",
    "SparHull",
    "damping_matrix",
]


class _HullBase(CaseModel):
    """Fields common to every hull: mesh resolution and placement.

    Attributes
    ----------
    panel_size : float or None
        Target panel edge length (m); ``None``: the generator's coarse default
        (1/16 of the largest horizontal dimension). Use at most 1/8 of the
        shortest wavelength ``2 pi g / omega_max^2``.
    position : [2] or [3]
        Translation of the generated hull in the body frame (m); z must stay 0
        (the mesh waterline is the still waterline).
    """

    panel_size: Optional[PositiveFloat] = None
    position: Annotated[list[float], Field(min_length=2, max_length=3)] = Field(default_factory=lambda: [0.0, 0.0])

    @field_validator("position")
    @classmethod
    def _on_waterline(cls, v: list[float]) -> list[float]:
        if len(v) == 3 and v[2] != 0.0:
            raise problems_error([("[2]", v[2], "the hull waterline must stay at z = 0; give [x, y] (m)")])
        return v[:2]


class BoxHull(_HullBase):
    """Rectangular barge ``length x breadth x draft`` (m), see :func:`moorsim.hydro.box_barge`."""

    type: Literal["box"]
    length: PositiveFloat
    breadth: PositiveFloat
    draft: PositiveFloat


class ShipHull(_HullBase):
    """Power-law (Wigley-type) ship hull, see :func:`moorsim.hydro.ship_hull` (m, -)."""

    type: Literal["ship"]
    lpp: PositiveFloat
    breadth: PositiveFloat
    draft: PositiveFloat
    block_coefficient: Annotated[float, Field(gt=0.0, lt=1.0)]
    waterplane_coefficient: Optional[Annotated[float, Field(gt=0.0, lt=1.0)]] = None


class MultihullHull(_HullBase):
    """``n_hulls`` parallel demihulls along x, see :func:`moorsim.hydro.multihull` (m, -)."""

    type: Literal["multihull"]
    n_hulls: Annotated[int, Field(ge=1)]
    hull_width: PositiveFloat
    spacing: PositiveFloat
    length: PositiveFloat
    draft: PositiveFloat
    block_coefficient: Annotated[float, Field(gt=0.0, le=1.0)] = 1.0
    waterplane_coefficient: Optional[Annotated[float, Field(gt=0.0, le=1.0)]] = None
    #: "auto": box (block_coefficient 1) or power-law demihulls; "pointed": wall-sided, flat-bottomed
    #: demihulls with ends pointed in plan and raked below the waterline (exact volume at any mesh)
    form: Literal["auto", "pointed"] = "auto"


class Brace(CaseModel):
    """A circular member between two points (pontoon, cross brace), body coordinates (m).

    Attributes
    ----------
    from, to : [x, y, z]
        End points of the member's axis (m); let each end reach into the member it joins.
        A brace crossing the waterline is cut on it; one wholly above it adds nothing.
    diameter : float
        Outer diameter (m).
    """

    model_config = ConfigDict(populate_by_name=True)

    start: Vec3 = Field(alias="from")
    end: Vec3 = Field(alias="to")
    diameter: PositiveFloat

    @model_validator(mode="after")
    def _has_length(self) -> Brace:
        if float(np.linalg.norm(np.subtract(self.end, self.start))) <= 1e-9 * max(self.diameter, 1.0):
            raise problems_error([("to", self.end, f"must differ from 'from' = {self.start} m "
                                                   "(a brace needs a length)")])
        return self


class SemisubmersibleHull(_HullBase):
    """Column-stabilised floater, see :func:`moorsim.hydro.semisubmersible` (m).

    ``braces`` add circular members between two points; with ``repeat_braces`` they are
    given for one sector (e.g. those of column 0, on ``-x``) and repeated at every column
    (rotated about z by ``360 / n_columns`` deg). OC4-DeepCwind
    (``tests/data/oc4_semi_hull.yaml``)::

        hull: {type: semisubmersible, column_diameter: 12.0, column_spacing: 50.0, draft: 20.0,
               heave_plate_diameter: 24.0, heave_plate_height: 6.0, center_column_diameter: 6.5,
               repeat_braces: true,
               braces: [{from: [14.43376, -15.0, -17.0], to: [14.43376, 15.0, -17.0], diameter: 1.6}, ...]}
    """

    type: Literal["semisubmersible"]
    column_diameter: PositiveFloat
    column_spacing: PositiveFloat
    draft: PositiveFloat
    n_columns: Annotated[int, Field(ge=3)] = 3
    pontoon_width: Optional[PositiveFloat] = None
    pontoon_height: Optional[PositiveFloat] = None
    heave_plate_diameter: Optional[PositiveFloat] = None
    heave_plate_height: Optional[PositiveFloat] = None
    center_column_diameter: Optional[PositiveFloat] = None
    braces: list[Brace] = Field(default_factory=list)
    repeat_braces: bool = False

    def brace_tuples(self) -> list[tuple[list[float], list[float], float]]:
        """The braces as ``(start, end, diameter)`` (m), for :func:`moorsim.hydro.semisubmersible`."""
        return [(b.start, b.end, b.diameter) for b in self.braces]


class SparHull(_HullBase):
    """Hull of revolution about z (spar, vertical cylinder), see :func:`moorsim.hydro.spar` (m).

    Either a plain cylinder, ``radius`` and ``draft`` with an optional heave plate at the
    keel (``heave_plate_diameter`` x ``heave_plate_height``), or a ``profile`` of
    ``[radius, z]`` points from the waterline (z = 0) to the keel, joined by straight
    generators (tapers; two points at one z make a step). OC3-Hywind::

        hull: {type: spar, profile: [[3.25, 0], [3.25, -4], [4.7, -12], [4.7, -120]]}
    """

    type: Literal["spar"]
    radius: Optional[PositiveFloat] = None
    draft: Optional[PositiveFloat] = None
    heave_plate_diameter: Optional[PositiveFloat] = None
    heave_plate_height: Optional[PositiveFloat] = None
    profile: Optional[list[Annotated[list[float], Field(min_length=2, max_length=2)]]] = None

    @model_validator(mode="after")
    def _one_shape(self) -> SparHull:
        plain = (self.radius, self.draft)
        if self.profile is not None:
            if any(v is not None for v in (*plain, self.heave_plate_diameter, self.heave_plate_height)):
                raise problems_error([("profile", NO_VALUE, "give either 'profile' or 'radius' and 'draft' "
                                                            "(with an optional heave plate), not both")])
            if len(self.profile) < 2:
                raise problems_error([("profile", self.profile, "needs at least two [radius, z] points")])
            return self
        if None in plain:
            raise problems_error([("", NO_VALUE, "a spar needs 'radius' and 'draft' (m), or a 'profile'")])
        if (self.heave_plate_diameter is None) != (self.heave_plate_height is None):
            raise problems_error([("heave_plate_height", self.heave_plate_height,
                                   "give both heave_plate_diameter and heave_plate_height, or neither")])
        if self.heave_plate_height is not None:
            if self.heave_plate_height >= self.draft:
                raise problems_error([("heave_plate_height", self.heave_plate_height,
                                       f"must be smaller than the draft {self.draft} m")])
            if self.heave_plate_diameter <= 2.0 * self.radius:
                raise problems_error([("heave_plate_diameter", self.heave_plate_diameter,
                                       f"must exceed the column diameter {2.0 * self.radius} m")])
        return self

    def profile_points(self) -> list[tuple[float, float]]:
        """The ``(radius, z)`` profile, waterline to keel (m)."""
        if self.profile is not None:
            return [(float(r), float(z)) for r, z in self.profile]
        r, t = float(self.radius), float(self.draft)
        if self.heave_plate_diameter is None:
            return [(r, 0.0), (r, -t)]
        top = -(t - float(self.heave_plate_height))
        rp = 0.5 * float(self.heave_plate_diameter)
        return [(r, 0.0), (r, top), (rp, top), (rp, -t)]


class MeshFileHull(_HullBase):
    """A mesh file Capytaine reads (``.gdf``, ``.dat``, ``.stl`` ...), body coordinates, m.

    ``panel_size`` is ignored (the file fixes the panels).
    """

    type: Literal["mesh"]
    file: str = Field(min_length=1)
    format: Optional[str] = None


HullConfig = Annotated[
    Union[BoxHull, ShipHull, MultihullHull, SemisubmersibleHull, SparHull, MeshFileHull],
    Field(discriminator="type"),
]


class FrequencyRange(CaseModel):
    """Evenly spaced wave frequencies ``min`` to ``max`` (rad/s), ``n`` of them."""

    min: PositiveFloat
    max: PositiveFloat
    n: Annotated[int, Field(ge=2)] = 30

    @model_validator(mode="after")
    def _ordered(self) -> FrequencyRange:
        if self.max <= self.min:
            raise problems_error([("max", self.max, f"must exceed min = {self.min} rad/s")])
        return self

    def values(self) -> np.ndarray:
        """The frequencies (rad/s)."""
        return np.linspace(self.min, self.max, self.n)


Matrix6 = Union[Annotated[list[float], Field(min_length=6, max_length=6)], list[list[float]]]


def damping_matrix(value: Optional[list], what: str) -> np.ndarray:
    """A (6, 6) matrix from a diagonal of six numbers or a 6x6 nested list (zeros for ``None``)."""
    if value is None:
        return np.zeros((6, 6))
    arr = np.asarray(value, dtype=float)
    if arr.shape == (6,):
        return np.diag(arr)
    if arr.shape == (6, 6):
        return arr
    from moorsim.errors import CaseError

    raise CaseError(f"{what}: shape {arr.shape}; expected six numbers (diagonal) or a 6x6 matrix")


def _check_matrix6(v: Optional[list], nonneg_diagonal: bool = True) -> Optional[list]:
    if v is None:
        return v
    if v and isinstance(v[0], list):
        if len(v) != 6 or any(len(r) != 6 for r in v):
            raise problems_error([("", NO_VALUE, f"expected six numbers (the diagonal) or a 6x6 matrix; found "
                                              f"{len(v)} rows of lengths {[len(r) for r in v]}")])
        diag = [v[i][i] for i in range(6)]
    else:
        diag = list(v)
    if nonneg_diagonal:
        bad = [(f"[{i}]", d, "diagonal damping must be >= 0") for i, d in enumerate(diag) if d < 0.0]
        if bad:
            raise problems_error(bad)
    return v


class MeshConvergence(CaseModel):
    """Grid-convergence (GCI) study of the BEM mesh, :func:`moorsim.analysis.mesh_convergence.mesh_convergence`.

    Attributes
    ----------
    panel_sizes : three floats
        Panel sizes (m) of the three meshes (the hull's own ``panel_size`` need not be one of them).
    omega : list of float
        Frequencies (rad/s) of the tabulated quantities (added mass, damping, excitation, free RAO).
    heading_deg : float
        Wave heading of the excitation and RAO (deg).
    """

    panel_sizes: Annotated[list[PositiveFloat], Field(min_length=3, max_length=3)]
    omega: Annotated[list[PositiveFloat], Field(min_length=1)]
    heading_deg: float = 0.0


class Hydro(CaseModel):
    """Source and extent of the hydrodynamic database, and the extra damping.

    Attributes
    ----------
    hull : HullConfig or None
        Hull to mesh and run through Capytaine (cached, see
        :func:`moorsim.hydro.compute_database`).
    database : str or None
        A moorsim hydro netCDF file (:func:`moorsim.hydro.save_database`) to load instead.
    wamit : str or None
        A WAMIT output root (``root.1``, ``root.3``, ``root.hst`` ...) to load instead.
    wamit_ulen : float
        WAMIT length scale ULEN (m).
    omega : FrequencyRange or list of float
        BEM frequencies (rad/s).
    headings_deg : list of float
        BEM wave headings relative to the body x axis (deg, direction of travel,
        counter-clockwise); include every heading of the sea states relative to the
        mean body yaw (others are interpolated linearly).
    lid : bool
        Irregular-frequency lid.
    mean_drift : bool
        Compute the far-field mean drift (needed for the mean drift load, slow drift
        and wave-drift damping).
    hydrostatics : {"database", "case"}
        Hydrostatic stiffness of the wave-frequency equations: the mesh's
        (consistent with the BEM hull) or the case body's.
    linear_damping : six numbers or 6x6, or None
        Extra linear damping (N s/m, N s/rad, N m s/rad) added to radiation damping
        at wave frequency and used at low frequency.
    quadratic_damping : six numbers or 6x6, or None
        Quadratic damping ``F = -B_q |v| v`` (N s^2/m^2, N m s^2/rad^2), linearised
        stochastically (``sqrt(8/pi) sigma_v B_q``, Borgman 1967).
    cache_dir : str or None
        Cache folder of BEM results (default ``$MOORSIM_CACHE_DIR`` or ``~/.cache/moorsim/hydro``).
    mesh_convergence : MeshConvergence or None
        GCI table of the mesh over three panel sizes, written by ``moorsim run``
        (``hydro/mesh_convergence.csv`` and ``.md``).
    """

    hull: Optional[HullConfig] = None
    database: Optional[str] = None
    wamit: Optional[str] = None
    wamit_ulen: PositiveFloat = 1.0
    omega: Union[FrequencyRange, Annotated[list[PositiveFloat], Field(min_length=2)]] = Field(
        default_factory=lambda: FrequencyRange(min=0.05, max=3.0, n=30))
    headings_deg: Annotated[list[float], Field(min_length=1)] = Field(default_factory=lambda: [0.0])
    lid: bool = True
    mean_drift: bool = True
    hydrostatics: Literal["database", "case"] = "database"
    linear_damping: Optional[Matrix6] = None
    quadratic_damping: Optional[Matrix6] = None
    cache_dir: Optional[str] = None
    mesh_convergence: Optional[MeshConvergence] = None

    @field_validator("linear_damping", "quadratic_damping")
    @classmethod
    def _matrix(cls, v: Optional[list]) -> Optional[list]:
        return _check_matrix6(v)

    @field_validator("omega")
    @classmethod
    def _increasing(cls, v):
        if isinstance(v, list):
            bad = [(f"[{i}]", v[i], f"must exceed omega[{i - 1}] = {v[i - 1]} rad/s (increasing frequencies)")
                   for i in range(1, len(v)) if v[i] <= v[i - 1]]
            if bad:
                raise problems_error(bad)
        return v

    @field_validator("headings_deg")
    @classmethod
    def _unique(cls, v: list[float]) -> list[float]:
        wrapped = [round(h % 360.0, 9) for h in v]
        bad = [(f"[{i}]", v[i], f"coincides with headings_deg[{wrapped.index(w)}] modulo 360 deg")
               for i, w in enumerate(wrapped) if wrapped.index(w) != i]
        if bad:
            raise problems_error(bad)
        return v

    @model_validator(mode="after")
    def _one_source(self) -> Hydro:
        given = [k for k in ("hull", "database", "wamit") if getattr(self, k) is not None]
        if len(given) != 1:
            found = ", ".join(given) if given else "none"
            raise problems_error([("", NO_VALUE, f"give exactly one of 'hull', 'database', 'wamit' (found: {found})")])
        return self

    def omega_values(self) -> np.ndarray:
        """BEM frequencies (rad/s)."""
        if isinstance(self.omega, FrequencyRange):
            return self.omega.values()
        return np.asarray(self.omega, dtype=float)

    def linear_damping_matrix(self) -> np.ndarray:
        """Extra linear damping (6, 6), body axes (N s/m ...)."""
        return damping_matrix(self.linear_damping, "hydro.linear_damping")

    def quadratic_damping_matrix(self) -> np.ndarray:
        """Quadratic damping (6, 6), body axes (N s^2/m^2 ...)."""
        return damping_matrix(self.quadratic_damping, "hydro.quadratic_damping")
