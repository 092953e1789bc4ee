"""Short texts of values for error messages, bounded while they are built.

``repr(value)[:80]`` first builds the whole text: for a list of a billion items
(a YAML alias bomb, a 10 MB table) that takes minutes and gigabytes before the
cut. :func:`short_repr` writes the same text as ``repr`` piece by piece and stops
as soon as it has enough, so its cost is bounded by ``limit`` whatever the value.
"""
from __future__ import annotations

import math
import reprlib
from collections.abc import Iterator, Mapping
from typing import Any

__all__ = ["short_list", "short_repr", "short_text"]

_ELLIPSIS = "..."
# integers longer than this (about 4500 digits) are never printed: beyond Python's default
# limit of 4300 digits, and still bounded if a user lifted that limit
_INT_BITS = 15_000
_OTHER = reprlib.Repr()
_OTHER.maxstring = _OTHER.maxother = 80


def short_text(text: str, limit: int = 80) -> str:
    """``text`` cut to at most ``limit`` characters (ending with ``...`` when cut)."""
    text = str(text)
    return text if len(text) <= limit else text[: max(limit - len(_ELLIPSIS), 0)] + _ELLIPSIS


def short_list(names: Any, limit: int = 12, empty: str = "none") -> str:
    """Comma-separated names, the first ``limit`` of them and how many there are in all."""
    shown: list[str] = []
    total = 0
    for name in names:
        if total < limit:
            shown.append(short_text(str(name), 40))
        total += 1
    if not shown:
        return empty
    return ", ".join(shown) + (f", ... ({total} in all)" if total > limit else "")


def short_repr(value: Any, limit: int = 80) -> str:
    """``repr(value)`` cut to at most ``limit`` characters, built in time bounded by ``limit``.

    Parameters
    ----------
    value : Any
        Usually raw case data: dicts, lists, strings, numbers, booleans, None.
    limit : int
        Longest text returned (characters).

    Returns
    -------
    str
        Equal to ``repr(value)`` when that is short enough, else its first
        ``limit - 3`` characters and ``...``.
    """
    parts: list[str] = []
    n = 0
    for piece in _pieces(value, limit + 1, set()):
        parts.append(piece)
        n += len(piece)
        if n > limit:
            break
    return short_text("".join(parts), limit)


def _pieces(value: Any, budget: int, active: set[int]) -> Iterator[str]:
    """Pieces of ``repr(value)`` in order; each at most ``budget`` characters long."""
    if isinstance(value, str):
        # the repr of a cut string, quotes included, is no longer than the cut + 2 + escapes
        yield repr(value[:budget]) if len(value) > budget else repr(value)
        return
    if isinstance(value, bool) or value is None:
        yield repr(value)
        return
    if isinstance(value, int):
        # Python refuses to print integers of more than 4300 digits (sys.get_int_max_str_digits);
        # below that repr is quick whatever the budget (a cut at the budget's bits, as before,
        # turned a 24-digit integer into the placeholder: found by tests/test_case_hostile.py)
        text = None
        if value.bit_length() <= _INT_BITS:
            try:
                text = repr(value)
            except ValueError:  # above the interpreter's digit limit
                pass
        yield text if text is not None else f"<integer of about {int(value.bit_length() * math.log10(2))} digits>"
        return
    if isinstance(value, float):
        yield repr(value)
        return
    if isinstance(value, (list, tuple, dict)) or isinstance(value, Mapping):
        if id(value) in active:  # recursive data: repr's own marker
            yield "[...]" if isinstance(value, list) else "{...}"
            return
        active.add(id(value))
        try:
            if isinstance(value, Mapping):
                yield "{"
                for i, (k, v) in enumerate(value.items()):
                    if i:
                        yield ", "
                    yield from _pieces(k, budget, active)
                    yield ": "
                    yield from _pieces(v, budget, active)
                yield "}"
            else:
                open_, close = ("[", "]") if isinstance(value, list) else ("(", ")")
                yield open_
                for i, v in enumerate(value):
                    if i:
                        yield ", "
                    yield from _pieces(v, budget, active)
                if isinstance(value, tuple) and len(value) == 1:
                    yield ","
                yield close
        finally:
            active.discard(id(value))
        return
    # anything else (numpy values, models, dates): reprlib's bounded repr
    yield _OTHER.repr(value)
