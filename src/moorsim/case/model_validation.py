"""Validating raw data into a pydantic model, with readable errors.

pydantic's ``ValidationError`` is turned into a :class:`~moorsim.errors.CaseError`
whose message has one line per problem::

    case.yaml: lines[2] 'L3'.segments[0].length = -5.0: must be > 0

(the human path, the bad value, what was expected). The command line prints
it as is, without a traceback.

The model is a parameter, so this module sits below :mod:`moorsim.case.schema`:
the schema (a variant of a case, :meth:`~moorsim.case.schema.Case.with_variant`)
and :mod:`moorsim.case.validation` both use it without importing each other.
"""
from __future__ import annotations

import types
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from moorsim.case.bounded_text import short_repr, short_text
from moorsim.case.number_bounds import magnitude_problems
from moorsim.case.paths import format_path
from moorsim.errors import CaseError

__all__ = ["MAX_PROBLEMS", "validate_model", "validation_messages"]

#: Problems listed in one error; the rest are counted (a 10 MB table can have 10^5 bad rows).
MAX_PROBLEMS = 25

M = TypeVar("M", bound=BaseModel)


def validate_model(model: type[M], data: Mapping[str, Any], source: str) -> M:
    """Validate raw data (dicts, lists, numbers, strings) into ``model``.

    Parameters
    ----------
    model : type of pydantic.BaseModel
        The model to build (:class:`~moorsim.case.schema.Case`).
    data : mapping
        Raw data as read from YAML (units SI, angles in ``*_deg`` fields).
    source : str
        Where the data came from (a file name), prefixed to every message.

    Returns
    -------
    model

    Raises
    ------
    CaseError
        One line per problem: ``<source>: <path> = <value>: <expected>``, at most
        :data:`MAX_PROBLEMS` of them; first, any number beyond
        :data:`moorsim.case.number_bounds.MAX_MAGNITUDE`.
    """
    # numbers no schema rule bounds (1e308 is finite) but that overflow the first square
    big, n_big = magnitude_problems(data, MAX_PROBLEMS)
    if big:
        more = [f"... and {n_big - len(big)} more such numbers"] if n_big > len(big) else []
        raise CaseError("\n".join(f"{source}: {m}" for m in big + more))
    try:
        return model.model_validate(dict(data))
    except ValidationError as exc:
        messages = validation_messages(exc, data, model)
        if len(messages) > MAX_PROBLEMS:
            more = len(messages) - MAX_PROBLEMS
            messages = messages[:MAX_PROBLEMS] + [f"... and {more} more problem{'s' if more > 1 else ''}"]
        raise CaseError("\n".join(f"{source}: {m}" for m in messages)) from None


def validation_messages(exc: ValidationError, data: Any = None, model: type[BaseModel] | None = None) -> list[str]:
    """One message per problem of a pydantic validation error.

    Parameters
    ----------
    exc : pydantic.ValidationError
        Raised by ``model.model_validate``.
    data : Any, optional
        The raw data that was validated (to print line names in paths).
    model : type of pydantic.BaseModel, optional
        The model validated (to list the allowed fields next to an unknown one).

    Returns
    -------
    list of str
        ``path = value: expected`` (``path: expected`` when the value is missing).
    """
    grouped: dict[str, list[str]] = {}
    heads: dict[str, str] = {}
    for err in exc.errors(include_url=False):
        loc = tuple(err["loc"])
        if err["type"] == "case_rule":
            base = format_path(loc, data) if loc else ""
            ctx = err.get("ctx", {})
            for (rel, value, expected), has_value in zip(ctx.get("problems", []), ctx.get("has_value", [])):
                path = _join(base, rel) or "<case>"
                head = f"{path} = {short_repr(value)}" if has_value else path
                grouped.setdefault(head, []).append(expected)
                heads.setdefault(head, head)
            continue
        path = format_path(loc, data)
        expected = _expected(err, loc, model)
        if err["type"] == "missing" or (err["type"] in _MODEL_RULES and isinstance(err.get("input"), Mapping)):
            head = path  # a rule of a whole block names what is wrong itself; its data is no help
        else:
            head = f"{path} = {_short_repr(err.get('input'))}"
        # Union members fail one by one on the same value: merge them into one line.
        if expected not in grouped.setdefault(head, []):
            grouped[head].append(expected)
    return [f"{head}: {' or '.join(exp)}" for head, exp in grouped.items()]


def _join(base: str, rel: str) -> str:
    if not rel:
        return base
    if not base:
        return rel
    return base + rel if rel.startswith("[") else f"{base}.{rel}"


def _short_repr(value: Any, limit: int = 80) -> str:
    # bounded while it is built: the value may be a list of a billion items
    return short_repr(value, limit)


#: pydantic error types of a validator's own ValueError/AssertionError.
_MODEL_RULES = frozenset({"value_error", "assertion_error"})

_SIMPLE: dict[str, str] = {
    "float_parsing": "expected a number",
    "float_type": "expected a number",
    "finite_number": "expected a finite number",
    "int_parsing": "expected an integer",
    "int_type": "expected an integer",
    "int_from_float": "expected an integer",
    "bool_parsing": "expected true or false",
    "bool_type": "expected true or false",
    "string_type": "expected a text string",
    "list_type": "expected a list",
    "tuple_type": "expected a list",
    "dict_type": "expected a mapping (key: value)",
    "model_type": "expected a mapping (key: value)",
    "model_attributes_type": "expected a mapping (key: value)",
    "missing": "required field is missing",
}


def _expected(err: Mapping[str, Any], loc: tuple[Any, ...], model: type[BaseModel] | None) -> str:
    """What was expected, in the words of an engineer (SI units implied)."""
    kind = err["type"]
    ctx = err.get("ctx") or {}
    if kind in _SIMPLE:
        return _SIMPLE[kind]
    if kind == "greater_than":
        return f"must be > {_num(ctx['gt'])}"
    if kind == "greater_than_equal":
        return f"must be >= {_num(ctx['ge'])}"
    if kind == "less_than":
        return f"must be < {_num(ctx['lt'])}"
    if kind == "less_than_equal":
        return f"must be <= {_num(ctx['le'])}"
    if kind == "too_short":
        return f"expected at least {ctx.get('min_length')} items, found {ctx.get('actual_length')}"
    if kind == "too_long":
        return f"expected at most {ctx.get('max_length')} items, found {ctx.get('actual_length')}"
    if kind == "string_too_short":
        return "must not be empty"
    if kind == "literal_error":
        return f"expected one of {ctx.get('expected')}"
    if kind == "extra_forbidden":
        fields = _fields_at(model, loc[:-1]) if model is not None else []
        return "unknown field" + (f"; allowed: {', '.join(fields)}" if fields else "")
    if kind in _MODEL_RULES:
        # the validator's own words, without pydantic's "Value error, " prefix
        return short_text(str(ctx.get("error", err.get("msg", kind))), 500)
    return short_text(str(err.get("msg", kind)), 500)


def _num(x: Any) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


def _fields_at(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str]:
    """Field names of the model found at a location of ``model`` (empty if none)."""
    tp: Any = model
    for element in loc:
        tp = _unwrap(tp)
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            field = tp.model_fields.get(str(element))
            if field is None:
                return []
            tp = field.annotation
            continue
        origin = typing.get_origin(tp)
        args = typing.get_args(tp)
        if origin is list and args:
            tp = args[0]
        elif origin is dict and len(args) == 2:
            tp = args[1]
        else:
            return []
    tp = _unwrap(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return list(tp.model_fields)
    return []


def _unwrap(tp: Any) -> Any:
    """Strip Annotated and Optional/Union-with-one-model from a type."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
            continue
        if origin is typing.Union or origin is types.UnionType:
            models = [a for a in typing.get_args(tp) if isinstance(a, type) and issubclass(a, BaseModel)]
            others = [a for a in typing.get_args(tp) if a is not type(None)]
            if len(models) == 1:
                tp = models[0]
                continue
            if len(others) == 1:
                tp = others[0]
                continue
        return tp
