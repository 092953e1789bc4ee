"""moorsim: mooring analysis of floating structures.

Catenary statics, lumped-mass line dynamics, floater hydrodynamics (through
Capytaine), frequency-domain and coupled time-domain analysis, design checks,
load-case batches and reports. SI units inside (N, m, s, kg, rad).
"""
from __future__ import annotations

__version__ = "0.1.0"

from . import kernel_cache as _kernel_cache  # noqa: E402  (before any kernel module compiles)

_kernel_cache.configure()

__all__ = ["catenary", "solve_line", "__version__"]


def __getattr__(name: str):
    # Lazy: importing moorsim stays cheap; the numba kernels load on first use.
    if name in ("catenary", "solve_line"):
        from .lines import catenary as _cat

        return getattr(_cat, name)
    raise AttributeError(f"module 'moorsim' has no attribute {name!r}")
