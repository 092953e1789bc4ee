"""Hypothesis strategies that corrupt valid case files (moorsim YAML and MoorDyn v2).

Used by ``tests/test_fuzz_case.py`` and ``tests/test_fuzz_moordyn.py``. The seeds are
the example studies and the test cases; each corruption is one of the ways a case
file goes wrong in practice: a wrong type or sign, NaN/inf, a missing or unknown key,
a duplicated name, a broken reference, a key given twice, a truncated or damaged file.
"""
from __future__ import annotations

import contextlib
import copy
import math
import os
import re
import signal
from pathlib import Path
from typing import Any

import yaml
from hypothesis import strategies as st

#: MOORSIM_FUZZ_RANDOM=1: the long fuzz runs draw new examples each time (exploration; a find is
#: then added as a test of its own, as test_case_hostile.py's magnitude test). Otherwise they are
#: derandomised like the rest (tests/conftest.py), so that a CI run fails only on a change of
#: moorsim's, not on the draw.
RANDOM = os.environ.get("MOORSIM_FUZZ_RANDOM") == "1"

ROOT = Path(__file__).resolve().parents[1]
YAML_SEEDS = sorted((ROOT / "examples").glob("*.yaml")) + sorted((ROOT / "tests" / "data").glob("*.yaml"))
MOORDYN_SEEDS: list[Path] = sorted((ROOT / "tests" / "data").glob("*.dat"))
#: MoorDyn texts moorsim writes for the YAML seeds (made on first use; keyed by a pseudo-path).
_WRITTEN: dict[Path, str] = {}


def moordyn_seeds() -> list[Path]:
    """The MoorDyn seeds: the files in tests/data and moorsim's own MoorDyn text of each YAML seed."""
    if not _WRITTEN:
        from moorsim.case import load_case
        from moorsim.system.moordyn_export import moordyn_text

        for path in YAML_SEEDS:
            try:
                _WRITTEN[path.with_suffix(".written.dat")] = moordyn_text(load_case(path))
            except Exception:  # a case the writer cannot write (e.g. a feature MoorDyn lacks) is no seed
                continue
        _TEXT_FILES.update(_WRITTEN)
    return MOORDYN_SEEDS + sorted(_WRITTEN)

#: Values that do not belong in a case field (type, sign, range, NaN/inf, size).
HOSTILE_VALUES: list[Any] = [
    math.nan, math.inf, -math.inf, -1.0, 0.0, -1e-300, 1e308, 1e-320, -7.697e6, 10**30, -5, 0, 1,
    True, False, None, "", "x", "nan", "-inf", "1e5", "7.697e6", "a" * 5000, [], {}, [1.0, 2.0, 3.0],
    [[1.0]], {"a": 1.0}, [math.nan] * 6, ["surge"], "surge", "body", "fixed",
]

#: Tokens that do not belong in a MoorDyn column.
HOSTILE_TOKENS: list[str] = [
    "nan", "NaN", "inf", "-inf", "1e400", "-1", "0", "-0.0", "abc", "1|2", "1|2|3", "R1A", "Body1", "Body",
    "Fixed", "Vessel", "Free", "Point", "99", "-", "9" * 30, "1" * 5000, "x" * 5000, "1.5", "0x10", "1e-320",
]

_TEXT_FILES: dict[Path, str] = {}
_DATA: dict[Path, Any] = {}


def seed_text(path: Path) -> str:
    if path not in _TEXT_FILES:
        _TEXT_FILES[path] = path.read_text(encoding="utf-8")
    return _TEXT_FILES[path]


def seed_data(path: Path) -> Any:
    if path not in _DATA:
        _DATA[path] = yaml.safe_load(seed_text(path))
    return copy.deepcopy(_DATA[path])


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path into the data (to mappings, lists and leaves)."""
    out = [prefix]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, prefix + (i,))
    return out


def _get(node: Any, path: tuple) -> Any:
    for k in path:
        node = node[k]
    return node


def _named_lists(data: Any) -> list[tuple]:
    """Paths of lists whose items carry a ``name`` (lines, variants, sea states, ...)."""
    return [p for p in _paths(data) if isinstance(_get(data, p), list) and len(_get(data, p)) >= 2
            and all(isinstance(x, dict) and "name" in x for x in _get(data, p))]


@st.composite
def corrupted_data(draw: st.DrawFn) -> tuple[str, str]:
    """(kind, YAML text) of a seed case whose data was corrupted once or twice, then dumped."""
    path = draw(st.sampled_from(YAML_SEEDS))
    data = seed_data(path)
    kinds = []
    for _ in range(draw(st.integers(1, 2))):
        paths = _paths(data)
        kind = draw(st.sampled_from(["value", "value", "value", "delete", "unknown_key", "duplicate_name",
                                     "broken_reference", "empty_list", "variant_path"]))
        kinds.append(kind)
        if kind == "value" and len(paths) > 1:
            p = draw(st.sampled_from(paths[1:]))
            _get(data, p[:-1])[p[-1]] = copy.deepcopy(draw(st.sampled_from(HOSTILE_VALUES)))
        elif kind == "delete" and len(paths) > 1:
            p = draw(st.sampled_from(paths[1:]))
            parent = _get(data, p[:-1])
            if isinstance(parent, (dict, list)):
                del parent[p[-1]]
        elif kind == "unknown_key":
            maps = [p for p in paths if isinstance(_get(data, p), dict)]
            p = draw(st.sampled_from(maps))
            _get(data, p)[draw(st.sampled_from(["lenght", "depht", "x", "name2", "EA", "mbl_"]))] = 1.0
        elif kind == "duplicate_name":
            lists = _named_lists(data)
            if lists:
                items = _get(data, draw(st.sampled_from(lists)))
                i, j = draw(st.integers(0, len(items) - 1)), draw(st.integers(0, len(items) - 1))
                items[j]["name"] = items[i]["name"] if i != j else items[(i + 1) % len(items)]["name"]
        elif kind == "broken_reference":
            refs = [p for p in paths if p and p[-1] in ("type", "damaged", "variants", "lines", "report_lines")
                    and not isinstance(_get(data, p), dict)]
            if refs:
                p = draw(st.sampled_from(refs))
                value = _get(data, p)
                _get(data, p[:-1])[p[-1]] = (["no_such_name"] if isinstance(value, list) else "no_such_name")
        elif kind == "empty_list":
            lists = [p for p in paths if p and isinstance(_get(data, p), list)]
            if lists:
                p = draw(st.sampled_from(lists))
                _get(data, p[:-1])[p[-1]] = []
        elif kind == "variant_path":
            analyses = data.setdefault("analyses", {}) if isinstance(data, dict) else {}
            if isinstance(analyses, dict):
                target = draw(st.sampled_from(["water.deptth", "lines.99.segments.0.length", "lines.*.lenght",
                                               "line_types.nope.ea", "lines.0.segments.0.length.x",
                                               "body.mass", "water.depth", "lines.-1.segments.0.length"]))
                value = draw(st.sampled_from([1.0, -1.0, math.nan, "x", 1e-3, 1e6]))
                variants = analyses.setdefault("variants", [])
                if isinstance(variants, list):
                    variants.append({"name": f"fuzz{len(variants)}", "set": {target: value}})
    return "+".join(kinds), yaml.safe_dump(data, sort_keys=False)


@st.composite
def corrupted_text(draw: st.DrawFn) -> tuple[str, str]:
    """(kind, text) of a seed case file damaged as text: truncated, a line lost or doubled, a byte changed."""
    path = draw(st.sampled_from(YAML_SEEDS))
    text = seed_text(path)
    lines = text.splitlines(keepends=True)
    kind = draw(st.sampled_from(["truncate", "drop_line", "double_line", "char", "tab", "alias_bomb", "deep"]))
    if kind == "truncate":
        text = text[: draw(st.integers(0, len(text)))]
    elif kind == "drop_line":
        i = draw(st.integers(0, len(lines) - 1))
        text = "".join(lines[:i] + lines[i + 1:])
    elif kind == "double_line":  # a key given twice (or a list item twice)
        i = draw(st.integers(0, len(lines) - 1))
        text = "".join(lines[: i + 1] + lines[i:])
    elif kind == "char":
        i = draw(st.integers(0, max(len(text) - 1, 0)))
        text = text[:i] + draw(st.sampled_from(list(":-[]{}&*!|>'\"%@`#,?\x00\ufeff"))) + text[i + 1:]
    elif kind == "tab":
        i = draw(st.integers(0, len(lines) - 1))
        text = "".join(lines[:i] + ["\t" + lines[i]] + lines[i + 1:])
    elif kind == "alias_bomb":
        n = draw(st.integers(3, 9))
        bomb = ['fuzz_a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
        for k in range(1, n):
            bomb.append(f"fuzz_{k}: &a{k} [" + ", ".join([f"*{'a' if k == 1 else f'a{k - 1}'}"] * 9) + "]")
        text = text + "\n" + "\n".join(bomb) + "\n"
    elif kind == "deep":
        depth = draw(st.sampled_from([50, 150, 5000]))
        text = text + "\nfuzz_deep: " + "[" * depth + "]" * depth + "\n"
    return kind, text


@st.composite
def corrupted_moordyn(draw: st.DrawFn) -> tuple[str, str]:
    """(kind, text) of a MoorDyn seed file with a token, a row, a header or the end damaged."""
    path = draw(st.sampled_from(moordyn_seeds()))
    lines = seed_text(path).splitlines()
    kind = draw(st.sampled_from(["token", "token", "token", "drop_token", "add_token", "drop_row",
                                 "double_row", "double_header", "drop_header", "truncate", "options"]))
    rows = [i for i, ln in enumerate(lines) if ln.split() and "---" not in ln and not ln.lstrip().startswith("(")]
    headers = [i for i, ln in enumerate(lines) if "---" in ln]
    if kind in ("token", "drop_token", "add_token"):
        i = draw(st.sampled_from(rows))
        fields = lines[i].split()
        j = draw(st.integers(0, len(fields) - 1))
        if kind == "token":
            fields[j] = draw(st.sampled_from(HOSTILE_TOKENS))
        elif kind == "drop_token":
            del fields[j]
        else:
            fields.insert(j, draw(st.sampled_from(HOSTILE_TOKENS)))
        lines[i] = "  ".join(fields)
    elif kind == "drop_row":
        del lines[draw(st.sampled_from(rows))]
    elif kind == "double_row":
        i = draw(st.sampled_from(rows))
        lines.insert(i, lines[i])
    elif kind == "double_header":
        i = draw(st.sampled_from(headers))
        lines.insert(i, lines[i])
    elif kind == "drop_header":
        del lines[draw(st.sampled_from(headers))]
    elif kind == "truncate":
        lines = lines[: draw(st.integers(0, len(lines)))]
    elif kind == "options":
        lines.insert(len(lines) - 1, f"{draw(st.sampled_from(HOSTILE_TOKENS))}   "
                     f"{draw(st.sampled_from(['WtrDpth', 'rho', 'g', 'kBot', 'dtM', 'FrictionCoefficient']))}")
    return kind, "\n".join(lines) + "\n"


class Hang(Exception):
    """Raised by :func:`hang_guard` when a call takes far longer than any honest case load."""


@contextlib.contextmanager
def hang_guard(seconds: int):
    """Turn a hang (an alias bomb, a runaway loop) into an exception instead of a frozen test run."""
    def on_alarm(signum, frame):
        raise Hang(f"no answer after {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def check_case_error_message(message: str, source: str) -> None:
    """What every CaseError message must be: lines naming the file and a place, bounded, no leaks."""
    assert message.strip(), "empty error message"
    assert len(message) < 20_000, f"error message of {len(message)} characters"
    for line in message.splitlines():
        assert line.startswith(source), f"line does not name the file: {line[:200]!r}"
        rest = line[len(source):]
        assert rest[:1] in (":", " "), line[:200]
        assert len(line) < 2_000, f"a line of {len(line)} characters: {line[:200]!r}"
        assert "Traceback" not in line and "pydantic" not in line.lower() and "Value error," not in line, line
        assert re.match(r"^(:\d+(:\d+)?)?:? \S", rest), f"no place named after the file: {line[:200]!r}"
        for empty in ("()", "( )", "= :", " at )", "got ;"):
            assert empty not in line, f"empty placeholder {empty!r} in {line[:300]!r}"
