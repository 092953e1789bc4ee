"""Numbers beyond any physical magnitude in raw case data, rejected before validation.

``diameter: 1.0e+308`` is a finite float, so the schema's finite-number rule lets it
through, and the first ``diameter ** 2`` of the submerged weight then overflows (Python
floats raise ``OverflowError`` there; numpy returns ``inf`` and the NaN shows up later,
far from its cause). Found by the long fuzz run of ``tests/test_fuzz_case.py``. No input
of a mooring case in SI units comes near :data:`MAX_MAGNITUDE` (the largest are body
inertias of 1e13 kg m^2 and axial stiffnesses of 1e11 N), and anything below it can be
squared and multiplied a few times without leaving the float range, so every number of
the raw data is held to it, wherever it sits, with the field named as the schema's own
errors name it.
"""
from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any

from moorsim.case.bounded_text import short_repr
from moorsim.case.paths import format_path

__all__ = ["MAX_MAGNITUDE", "magnitude_problems"]

#: largest magnitude of a number in a case file (SI units)
MAX_MAGNITUDE = 1e30


def _items(node: Any) -> Iterator[tuple[str | int, Any]]:
    return ((str(k), v) for k, v in node.items()) if isinstance(node, Mapping) else enumerate(node)


def magnitude_problems(data: Any, limit: int = 25) -> tuple[list[str], int]:
    """``path = value: expected`` texts of the numbers of ``data`` (dicts and lists) whose
    magnitude exceeds :data:`MAX_MAGNITUDE` (the first ``limit``, in the order of the data), and
    how many there are in all.

    NaN and infinity are left to the schema, which names them as such. The walk is iterative
    (the YAML reader bounds the nesting, data built in Python need not be), builds no location
    for a number in range (a 10 MB table holds a million of them), and walks a list or mapping
    met again (a YAML alias, or ``[x] * 10`` nine times over: 10^9 numbers in 9 lists) once, at
    its first location.
    """
    found: list[str] = []
    total = 0
    seen = {id(data)}
    stack: list[tuple[tuple[str | int, ...], Iterator[tuple[str | int, Any]]]] = [((), _items(data))]
    while stack:
        loc, items = stack[-1]
        for key, x in items:
            kind = type(x)
            if kind is bool:
                continue
            if kind is float or kind is int or isinstance(x, (int, float)):
                # exact for an int (10**400 too); NaN compares false and is the schema's, as is inf
                if -MAX_MAGNITUDE <= x <= MAX_MAGNITUDE or (isinstance(x, float) and not math.isfinite(x)):
                    continue
            elif isinstance(x, (Mapping, list, tuple)):
                if id(x) not in seen:
                    seen.add(id(x))
                    stack.append((loc + (key,), _items(x)))
                    break  # walk it now; this level's iterator resumes after it
                continue
            else:
                continue
            total += 1
            if len(found) < limit:
                found.append(f"{format_path(loc + (key,), data)} = {short_repr(x, 40)}: beyond any physical "
                             f"magnitude (expected |value| <= {MAX_MAGNITUDE:g} in SI units)")
        else:
            stack.pop()
    return found, total
