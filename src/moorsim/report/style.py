"""What every figure shares: units picked by magnitude, distinct line styles, legends.

Figures read SI values (N, N m) and show them in the unit that suits their size,
so that a 300 N restoring force reads ``300 N`` and not ``0.0003 MN``
(:func:`force_unit`, :func:`moment_unit`). Many lines or variants (the FPSO's 12
lines, the semi's 13 variants) get colours *and* line styles that are all
different (:func:`series_styles`), and a panel with several series always says
which is which (:func:`legend`).
"""
from __future__ import annotations

from typing import Iterable

import numpy as np

__all__ = ["force_unit", "header_unit", "is_round_off", "legend", "moment_unit", "scaled_unit", "series_styles",
           "spectrum_unit"]

#: lengths and angles below this are printed as 0: round-off of a symmetric system (1e-15 m of
#: sway, 3e-15 deg of yaw in a collinear sea), not a result
ROUND_OFF = {"m": 1e-9, "deg": 1e-9, "m/m": 1e-9, "deg/m": 1e-9, "rad": 1e-11}


def is_round_off(x: float, unit: str) -> bool:
    """True if ``x`` (in ``unit``) is a length or angle too small to be a result (:data:`ROUND_OFF`)."""
    return abs(x) < ROUND_OFF.get(unit, 0.0)


def header_unit(header: str) -> str:
    """The unit in a column header's last parentheses: ``"mean (deg)"`` -> ``"deg"``; ``""`` if none."""
    h = header.rstrip()
    if not h.endswith(")") or "(" not in h:
        return ""
    return h[h.rindex("(") + 1:-1].strip()


#: (factor to multiply SI values by, prefix), largest first
_PREFIXES = ((1e-6, "M"), (1e-3, "k"), (1.0, ""))


def _largest(values: Iterable | float) -> float:
    a = np.abs(np.asarray(values, dtype=float)).ravel()
    a = a[np.isfinite(a)]
    return float(a.max()) if a.size else 0.0


def scaled_unit(values, base: str) -> tuple[float, str]:
    """Factor and unit label for SI ``values`` of unit ``base`` (``"N"``, ``"N m"``, ``"Pa"``).

    The prefix (M, k, none) is the largest whose scaled maximum is at least 1:
    ``3e5 N -> 300 kN``, ``300 N -> 300 N``, ``2.4e7 N -> 24 MN``. All-zero or
    non-finite data keep the base unit.

    Returns
    -------
    (float, str)
        Multiply the values by the factor to plot them in the unit.
    """
    top = _largest(values)
    for factor, prefix in _PREFIXES:
        if top * factor >= 1.0:
            return factor, f"{prefix}{base}"
    return 1.0, base


def force_unit(values) -> tuple[float, str]:
    """:func:`scaled_unit` for forces (N, kN, MN)."""
    return scaled_unit(values, "N")


def moment_unit(values) -> tuple[float, str]:
    """:func:`scaled_unit` for moments (N m, kN m, MN m)."""
    return scaled_unit(values, "N m")


def spectrum_unit(values, base: str = "N") -> tuple[float, str]:
    """Factor and label for a spectral density of a force, ``N^2 s/rad`` scaled as ``(kN)^2 s/rad``."""
    top = _largest(values)
    for factor, prefix in _PREFIXES:
        if top * factor * factor >= 1.0:
            return factor * factor, f"{prefix}{base}² s/rad"
    return 1.0, f"{base}² s/rad"


#: tab20's dark shades then its light ones: 20 colours, neighbours of different hue
_COLOURS = [f"C{i}" for i in range(10)]
_TAB20 = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
    "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5", "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5",
]
_DASHES = ["-", "--", "-.", ":"]


def series_styles(n: int) -> list[dict]:
    """``n`` matplotlib styles (``color``, ``linestyle``), no two alike.

    Up to 6 series: solid lines of matplotlib's default colours. More: the 20
    colours of ``tab20`` (dark shades first) and four line styles in turn, so that
    neighbouring series differ in both; up to 80 combinations are all distinct,
    beyond that colours and styles repeat in a longer cycle (and the legend still
    names every series).
    """
    if n <= 6:
        return [{"color": _COLOURS[i], "linestyle": "-"} for i in range(n)]
    out = []
    for i in range(n):
        colour = _TAB20[i % 20]
        dash = _DASHES[(i + i // 20) % 4]  # after 20, the style shifts: (colour, dash) stay distinct to 80
        out.append({"color": colour, "linestyle": dash})
    return out


def legend(ax, n_series: int | None = None, **kwargs):
    """A legend sized for its number of entries (columns, small font), or None without labels.

    Put outside the axes on the right when there are more than 8 entries, so that
    it covers no curve.
    """
    handles, labels = ax.get_legend_handles_labels()
    if not labels:
        return None
    n = n_series or len(labels)
    opts = {"fontsize": 7 if n <= 8 else 6}
    if n > 8:
        opts.update(ncol=1 + (n - 1) // 16, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    opts.update(kwargs)
    return ax.legend(handles, labels, **opts)
