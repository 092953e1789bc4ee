"""Hostile input and ill-posed problems at case load (issue 14, first part).

References (no value here is moorsim's own output pasted back):
- YAML: the YAML 1.1 and 1.2 specifications (yaml.org): 1.1 reads ``1e5`` as text, 1.2 as a
  float; duplicate keys are an error in both, PyYAML keeps the last silently. PyYAML's own
  loader is the reference for what the fast reader must return.
- The "billion laughs" alias bomb: nine levels of nine aliases, 9^9 = 387 420 489 strings.
- Line reach: a line of intact segments stretched to their breaking loads is at most
  ``sum L_i (1 + MBL_i / EA_i)`` long; MoorPy 1.3.0's elastic catenary (an independent
  solver) confirms that a line just shorter than that needs more than its MBL to reach.
"""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from fuzz_cases import Hang, hang_guard
from hypothesis import example, given, settings
from hypothesis import strategies as st

from moorsim.case import case_from_dict, load_case, load_case_data
from moorsim.case.bounded_text import short_list, short_repr
from moorsim.case.line_reach import NO_MBL_STRAIN, slack_warnings, strain_at_mbl
from moorsim.case.yaml_safe import ALIAS_ALLOWANCE, C_LOADER, MAX_DEPTH, load_yaml
from moorsim.errors import CaseError

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
# every shipped case file (tests/data/reference_figures.yaml holds the studies' published figures, not a case)
SEEDS = sorted((ROOT / "examples").glob("*.yaml")) + sorted(p for p in DATA.glob("*.yaml")
                                                            if p.name != "reference_figures.yaml")
OC4 = DATA / "oc4_semi.yaml"
BARGE = DATA / "barge_multisegment.yaml"


def billion_laughs(levels: int = 9) -> str:
    """The classic alias bomb: ``levels`` levels of nine aliases each (9^levels strings)."""
    out = ['lol0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for k in range(1, levels):
        out.append(f"lol{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 9) + "]")
    return "\n".join(out) + "\n"


def case_error(text: str, tmp_path: Path, name: str = "case.yaml") -> str:
    path = tmp_path / name
    path.write_text(text)
    try:
        with hang_guard(120):
            with pytest.raises(CaseError) as info:
                load_case(path)
    except Hang:
        pytest.fail("load_case hung")
    assert info.value.__cause__ is None
    return str(info.value)


# ------------------------------------------------------------------------------------------
# YAML: alias bombs, recursion, depth
# ------------------------------------------------------------------------------------------
def test_alias_bomb_is_refused_before_anything_is_built(tmp_path):
    text = OC4.read_text() + billion_laughs(9)
    assert len(text) < 4600  # the size of the bomb reported in the issue
    msg = case_error(text, tmp_path)
    # 9^9 = 387 420 489 strings (and the lists holding them), from a file of a few hundred values
    import re

    found = re.search(r"aliases expand the data to (\S+) values from the (\d+) written", msg)
    assert found and float(found.group(1)) >= 9**9 and int(found.group(2)) < 1000
    assert msg.startswith(f"{tmp_path / 'case.yaml'}:{text.count(chr(10))}:")  # the line of the worst alias


def test_alias_bomb_in_a_case_field_and_through_the_command(tmp_path):
    from typer.testing import CliRunner

    from moorsim.cli import app

    text = OC4.read_text().replace("description: OC4-DeepCwind semi mooring, intact",
                                   billion_laughs(8) + "description: *l7")
    path = tmp_path / "bomb.yaml"
    path.write_text(text)
    with hang_guard(120):
        res = CliRunner().invoke(app, ["statics", str(path)])
    assert res.exit_code == 1
    assert "aliases expand the data" in res.output and "Traceback" not in res.output


def test_honest_anchors_are_accepted_and_expanded():
    data = load_case_data(OC4)
    text = OC4.read_text().replace("segments: [{type: main, length: 835.5, n_elements: 20}]",
                                   "segments: &seg [{type: main, length: 835.5, n_elements: 20}]", 1)
    text = text.replace("segments: [{type: main, length: 835.5, n_elements: 20}]", "segments: *seg")
    assert text.count("*seg") == 2
    assert load_yaml(text, "x.yaml") == data
    # allowance: aliases may add ALIAS_ALLOWANCE values to a small file
    n = ALIAS_ALLOWANCE // 10
    ok = "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9]\nb: [" + ", ".join(["*a"] * n) + "]\n"
    assert len(load_yaml(ok)["b"]) == n


def test_recursive_alias_is_refused():
    with pytest.raises(CaseError, match=r"x\.yaml:1:\d+: alias \*a refers to a collection that contains it"):
        load_yaml("a: &a [1, *a]\n", "x.yaml")


def test_nesting_deeper_than_the_limit_is_refused():
    ok = "a: " + "[" * (MAX_DEPTH - 1) + "]" * (MAX_DEPTH - 1)
    assert load_yaml(ok) is not None
    with pytest.raises(CaseError, match=f"nested more than {MAX_DEPTH} deep"):
        load_yaml("a: " + "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1))


def test_very_deep_nesting_does_not_crash_the_interpreter():
    """libyaml's composer recurses in C: PyYAML's C loader crashes (SIGSEGV) near 40 000 levels."""
    code = ("from moorsim.case.yaml_safe import load_yaml\n"
            "from moorsim.errors import CaseError\n"
            "try:\n    load_yaml('a: ' + '[' * 200000 + ']' * 200000)\n"
            "except CaseError as e:\n    print('refused:', e)\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "refused:" in res.stdout and "nested more than" in res.stdout


@pytest.mark.parametrize("text, message", [
    ("a: 1" + "0" * 5000, r"cannot read '10000.*\.\.\. as int"),  # Python refuses > 4300 digits
    ("a: 2001-13-45", r"cannot read '2001-13-45' as timestamp: month must be in 1\.\.12"),
    ("a: !!float abc", r"cannot read 'abc' as float"),
    ("a: [1,\nb: 2", r"x\.yaml:[23]:\d+: YAML syntax error"),  # the C and Python parsers point differently
    ("a: 1\n---\nb: 2", r"x\.yaml:2:1: YAML syntax error: expected a single document"),
], ids=["huge-int", "bad-date", "bad-float", "syntax", "two-documents"])
@pytest.mark.parametrize("pure_python", [False, True])
def test_yaml_value_and_syntax_errors_are_case_errors(text, message, pure_python):
    with pytest.raises(CaseError, match=message):
        load_yaml(text, "x.yaml", pure_python=pure_python)


# ------------------------------------------------------------------------------------------
# error texts bounded while they are built
# ------------------------------------------------------------------------------------------
_json = st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=30),
                     lambda c: st.lists(c, max_size=6) | st.tuples(c) | st.dictionaries(st.text(max_size=5), c,
                                                                                         max_size=4),
                     max_leaves=40)


@settings(max_examples=300, deadline=None)
@given(value=_json, limit=st.integers(4, 120))
@example(value=604_462_909_807_314_587_353_088, limit=4)  # 2**79: was the placeholder, not "604..."
def test_short_repr_is_repr_cut_to_the_limit(value, limit):
    full = repr(value)
    short = short_repr(value, limit)
    assert len(short) <= limit
    if len(full) <= limit:
        assert short == full
    else:
        assert short.endswith("...") and full.startswith(short[:-3])


def test_short_repr_of_ten_billion_values_is_immediate():
    x: list = [7.697e6] * 10
    for _ in range(9):
        x = [x] * 10  # 10^10 leaves, shared
    with hang_guard(30):
        text = short_repr(x)
    assert len(text) == 80 and text.startswith("[[[[[[[[[[7697000.0, 7697000.0")
    assert short_repr(10**5000).startswith("<integer of about 5000 digits")
    assert short_list(f"L{i}" for i in range(100000)) == "L0, L1, L2, L3, L4, L5, L6, L7, L8, L9, L10, L11, " \
                                                         "... (100000 in all)"


def test_validation_error_of_a_huge_value_is_short_and_quick():
    big: list = [1.0] * 10
    for _ in range(8):
        big = [big] * 10  # 10^9 numbers where one number is expected
    data = load_case_data(OC4)
    data["water"]["depth"] = big
    with hang_guard(60):
        with pytest.raises(CaseError) as info:
            case_from_dict(data, source="case.yaml")
    msg = str(info.value)
    assert msg.startswith("case.yaml: water.depth = [[[[[[[[[1.0, 1.0") and len(msg.splitlines()[0]) < 200


def test_many_problems_are_counted_not_all_printed():
    data = load_case_data(OC4)
    data["lines"] = [dict(data["lines"][0], name=f"L{i}", segments=[{"type": "nope", "length": 1.0}])
                     for i in range(200)]
    with pytest.raises(CaseError) as info:
        case_from_dict(data, source="c.yaml")
    lines = str(info.value).splitlines()
    assert len(lines) == 26 and lines[-1] == "c.yaml: ... and 175 more problems"


# ------------------------------------------------------------------------------------------
# duplicate keys
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("pure_python", [False, True])
def test_key_given_twice_names_the_key_and_both_lines(pure_python, tmp_path):
    text = OC4.read_text().replace("water: {depth: 200.0, density: 1025.0, gravity: 9.80665}",
                                   "water:\n  depth: 30\n  density: 1025.0\n  depth: 300")
    first = text.splitlines().index("  depth: 30") + 1
    with pytest.raises(CaseError) as info:
        load_yaml(text, "case.yaml", pure_python=pure_python)
    assert str(info.value) == (f"case.yaml:{first + 2}: water.depth: the key 'depth' is given twice in one mapping "
                               f"(lines {first} and {first + 2}); YAML would keep the last silently: remove one")


@pytest.mark.parametrize("text, where", [
    ("lines:\n- name: a\n  name: b\n", "lines[0].name"),
    ("a: {b: 1, c: 2, b: 3}\n", "a.b"),
    ("a: 1\n'a': 2\n", "a"),  # quoted or not, the same key
    ("x:\n  - [1]\n  - {k: 1, k: 1}\n", "x[1].k"),
])
def test_duplicate_key_anywhere(text, where):
    with pytest.raises(CaseError, match=rf"^x\.yaml:\d+: {re_escape(where)}: the key .* is given twice"):
        load_yaml(text, "x.yaml")


def re_escape(s: str) -> str:
    import re

    return re.escape(s)


def test_merge_keys_may_be_overridden():
    assert load_yaml("base: &b {a: 1, c: 3}\nd:\n  <<: *b\n  a: 2\n") == {"base": {"a": 1, "c": 3},
                                                                        "d": {"a": 2, "c": 3}}


# ------------------------------------------------------------------------------------------
# the C loader and the fast reader give PyYAML's data
# ------------------------------------------------------------------------------------------
def test_c_loader_is_used_where_installed():
    assert C_LOADER == bool(getattr(yaml, "__with_libyaml__", False))


@pytest.mark.parametrize("path", SEEDS, ids=lambda p: p.name)
def test_fast_reader_gives_pyyaml_data(path):
    from moorsim.case.yaml_safe import _LOADERS

    text = path.read_text()
    expected = yaml.load(text, Loader=_LOADERS[True][1])  # PyYAML's own constructor, pure Python
    assert load_yaml(text, path.name) == expected
    assert load_yaml(text, path.name, pure_python=True) == expected


def test_fast_reader_on_tags_anchors_and_yaml_11_scalars():
    text = ("a: [1, 2.5, '3', ~, yes, no, 0x1f, 017, 1:30, 2001-12-14, .inf, 7.697e6, -.5, '1e5', \"x\", 1_000]\n"
            "b: !!str 12\nc: &c {d: [e]}\nf: *c\ng: !!binary aGVsbG8=\n")
    data = load_yaml(text)
    assert data["a"] == yaml.safe_load(text)["a"][:11] + [7697000.0, -0.5, "1e5", "x", 1000]
    assert data["b"] == "12" and data["f"] == {"d": ["e"]} and data["g"] == b"hello"


# ------------------------------------------------------------------------------------------
# numbers written with an exponent are numbers
# ------------------------------------------------------------------------------------------
def test_exponent_numbers_are_numbers_in_data_and_messages(tmp_path):
    text = OC4.read_text().replace("ea: 7.536e8", "ea: -7.697e6")
    msg = case_error(text, tmp_path)
    assert "line_types.main.ea = -7697000.0: must be > 0" in msg
    ok = OC4.read_text().replace("ea: 7.536e8", "ea: 7.697e6\n    mbl: 1e7")
    path = tmp_path / "ok.yaml"
    path.write_text(ok)
    lt = load_case(path).line_types["main"]
    assert lt.ea == 7.697e6 and lt.mbl == 1.0e7
    assert load_yaml("set: {water.depth: 1.1e2}")["set"]["water.depth"] == 110.0


# ------------------------------------------------------------------------------------------
# lines that cannot reach their anchor, and lines far too long
# ------------------------------------------------------------------------------------------
def _one_line_case(length: float, span: float, *, mbl: float | None = 6.0e6, ea: float = 5.0e8,
                   table: list | None = None, depth: float = 100.0, attachments: list | None = None,
                   segments: list | None = None) -> dict:
    lt = {"diameter": 0.1, "mass_per_length": 100.0, "ea": ea}
    if mbl is not None:
        lt["mbl"] = mbl
    if table is not None:
        lt["tension_strain"] = table
    return {"name": "one", "water": {"depth": depth}, "line_types": {"chain": lt},
            "lines": [{"name": "L1", "anchor": [span, 0.0], "fairlead": [0.0, 0.0, -10.0], "fairlead_on": "fixed",
                       "segments": segments or [{"type": "chain", "length": length}],
                       "attachments": attachments or []}]}


def test_line_too_short_names_line_lengths_and_strain():
    # the issue's case: the barge's stern lines cut to 80 m by a variant, 681 m from their anchors
    data = load_case_data(BARGE)
    data["analyses"]["variants"].append({"name": "cut", "set": {"lines.*.segments.-1.length": 80.0}})
    case = case_from_dict(data)
    with pytest.raises(CaseError) as info:
        case.with_variant("cut")
    msg = str(info.value)
    fair = np.array([-50.0, 10.0, -3.0])
    anchor = np.array([-600.0, 400.0, -100.0])
    D = float(np.linalg.norm(fair - anchor))
    eps = 6.0e6 / 5.9e8  # chain MBL / EA of the barge file
    assert msg.startswith("variant 'cut': lines[2] 'stern_port': too short to reach its anchor: it is 80 m long "
                          f"(unstretched) and its fairlead is {D:.6g} m from its anchor, a strain of "
                          f"{100 * (D / 80.0 - 1):.4g} %")
    assert f"reaches at most {80 * (1 + eps):.6g} m" in msg and f"needs at least {D / (1 + eps):.6g} m" in msg
    assert "lines[3] 'stern_starboard'" in msg  # every line that is too short


def test_threshold_is_the_strain_at_mbl_and_moorpy_agrees_the_line_would_break():
    from moorpy.Catenary import catenary as moorpy_catenary

    span, mbl, ea = 500.0, 6.0e6, 5.0e8
    D = math.hypot(span, 90.0)                  # fairlead 90 m above the anchor
    L_min = D / (1.0 + mbl / ea)                 # the shortest line that can reach without breaking
    case_from_dict(_one_line_case(L_min * (1 + 1e-9), span))
    with pytest.raises(CaseError, match=r"lines\[0\] 'L1': too short to reach its anchor"):
        case_from_dict(_one_line_case(L_min * (1 - 1e-6), span))
    # independent: MoorPy's elastic catenary for a line 0.1 % shorter needs more than the MBL at the fairlead
    L = L_min * (1 - 1e-3)
    w = (100.0 - 1025.0 * math.pi * 0.1**2 / 4) * 9.80665
    fAH, fAV, fBH, fBV, info = moorpy_catenary(span, 90.0, L, ea, w, CB=0.0)
    assert math.hypot(fBH, fBV) > mbl


def test_strain_at_mbl_from_a_tension_strain_table():
    from moorsim.case.line_types import LineType

    table = [[0.01, 1.0e6], [0.05, 6.0e6]]
    lt = LineType(diameter=0.2, mass_per_length=30.0, ea=1.5e8, mbl=5.0e6, tension_strain=table).resolved("p")
    # table at 5 MN: 0.01 + (5e6 - 1e6) / ((6e6 - 1e6) / 0.04) = 0.042 > MBL / EA = 0.0333
    assert strain_at_mbl(lt) == pytest.approx(0.042, rel=1e-12)
    lt = LineType(diameter=0.2, mass_per_length=30.0, ea=1.5e8).resolved("p")
    assert strain_at_mbl(lt) == NO_MBL_STRAIN == 1.0
    with pytest.raises(CaseError, match="100 %, assumed as it has no MBL"):
        case_from_dict(_one_line_case(100.0, 500.0, mbl=None))


def test_multi_segment_capacity_is_the_sum_of_segment_stretches():
    segs = [{"type": "chain", "length": 300.0}, {"type": "chain", "length": 100.0}]
    D = math.hypot(405.0, 90.0)
    capacity = 400.0 * (1 + 6.0e6 / 5.0e8)
    assert D > capacity  # 414.9 > 404.8
    with pytest.raises(CaseError, match=f"reaches at most {capacity:.6g} m"):
        case_from_dict(_one_line_case(0.0, 405.0, segments=segs))


def test_line_far_longer_than_its_path_gets_a_warning(tmp_path, caplog):
    data = _one_line_case(4969.0, 80.0)
    path = tmp_path / "long.yaml"
    path.write_text(yaml.safe_dump(data))
    with caplog.at_level("WARNING", logger="moorsim.case"):
        load_case(path)
    assert len(caplog.records) == 1
    # span 80 m, height 90 m: no more than 170 m of a sinking line can hang and lie straight
    assert caplog.records[0].getMessage() == (
        f"{path}: lines[0] 'L1': 4969 m long, but its anchor is 80 m away horizontally and 90 m vertically from "
        "its fairlead: no more than 170 m (span + height) can hang and lie straight, so 4799 m lie slack on the "
        "seabed and the line gives no horizontal restoring; check its length and anchor")


def test_no_warning_below_the_bound_nor_for_a_buoyed_line():
    assert slack_warnings(case_from_dict(_one_line_case(169.0, 80.0))) == []
    # a buoy can lift a loop of line to the surface and back: 2 x depth more before slack is certain
    buoyed = _one_line_case(0.0, 80.0, segments=[{"type": "chain", "length": 150.0}, {"type": "chain", "length": 150.0}],
                            attachments=[{"joint": 1, "volume": 10.0}])
    assert slack_warnings(case_from_dict(buoyed)) == []
    buoyed["lines"][0]["segments"][1]["length"] = 300.0  # 450 m > 170 + 200
    assert "2 x depth x 1 buoyant part" in slack_warnings(case_from_dict(buoyed))[0]


@pytest.mark.parametrize("path", [p for p in SEEDS if p.name != "fpv_pentamaran.yaml"], ids=lambda p: p.name)
def test_the_studies_have_no_slack_line_warning(path):
    assert slack_warnings(load_case(path)) == []


def test_the_fpv_study_longest_lines_are_slack():
    """The FPV paper's 304.53 m lines on anchors 153 m away (Table 4 with the anchors fixed, the
    example's reconstruction) cannot lie straight: 171 m of span + height, the rest slack on the
    seabed; the warning says so, once per line (the study's shorter variants do not get it)."""
    case = load_case(ROOT / "examples" / "fpv_pentamaran.yaml")
    warns = slack_warnings(case)
    assert len(warns) == len(case.lines) and all("lie slack on the seabed" in w for w in warns)
    shortest = [v.name for v in case.analyses.variants if "154" in v.name]
    for name in shortest:
        assert slack_warnings(case.with_variant(name)) == []


# ------------------------------------------------------------------------------------------
# variants validated at load
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("target, value, message", [
    ("water.deptth", 110.0, r"variant 'v': water\.deptth = 110\.0: unknown field; allowed: depth"),
    ("lines.7.segments.0.length", 800.0, r"variant 'v': override 'lines\.7\.segments\.0\.length': lines\[7\] is out "
                                         r"of range; the list has 3 items"),
    ("lines.*.segments.0.lenght", 800.0, r"variant 'v': lines\[0\] 'L1'\.segments\[0\]\.lenght = 800\.0: unknown "
                                         r"field"),
    ("water.depth", -1.0, r"variant 'v': water\.depth = -1\.0: must be > 0"),
])
def test_every_variant_is_checked_at_load(target, value, message, tmp_path):
    data = load_case_data(OC4)
    data["analyses"]["variants"] = [{"name": "ok", "set": {"water.depth": 210.0, "lines.1.anchor": [-837.6, 0.0]}},
                                    {"name": "v", "set": {target: value}}]
    msg = case_error(yaml.safe_dump(data), tmp_path)
    assert msg.startswith(f"{tmp_path / 'case.yaml'}: ")
    import re

    assert re.search(message, msg), msg


def test_time_domain_variants_must_exist():
    from moorsim.case.overrides import check_variants

    case = load_case(ROOT / "examples" / "fpv_pentamaran.yaml")
    data = case.to_dict()
    data["analyses"]["time_domain"]["variants"] = ["length_254.53", "length_9"]
    with pytest.raises(CaseError, match=r"^c\.yaml: analyses\.time_domain\.variants\[1\] = 'length_9': is not a "
                                        r"variant; known: length_254\.53"):
        check_variants(case_from_dict(data), "c.yaml")


def test_the_parsers_own_depth_limit_reads_as_moorsims():
    """libyaml >= 0.2.5 refuses 1000 levels itself, before moorsim's count sees MAX_DEPTH (CI's wheel does)."""
    from moorsim.case.yaml_safe import _syntax_error
    exc = yaml.scanner.ScannerError(None, None, "exceeded maximum nesting depth",
                                    yaml.Mark("<yaml>", 1002, 0, 1002, None, None))
    err = _syntax_error(exc, "x.yaml")
    assert f"nested more than {MAX_DEPTH} deep" in str(err) and str(err).startswith("x.yaml:1:1003")


@pytest.mark.parametrize("value, shown", [(1.0e308, "1e+308"), (-1e31, "-1e+31"), (10 ** 400, "1" + "0" * 36 + "...")])
def test_a_number_beyond_physical_magnitude_is_named(value, shown):
    """Found by the long fuzz run: ``diameter: 1.0e+308`` is finite, passed the schema and overflowed
    the first ``diameter ** 2`` (OverflowError, a traceback). Any number is held to 1e30 before validation."""
    data = load_case_data(OC4)
    name = next(iter(data["line_types"]))
    data["line_types"][name]["diameter"] = value
    data["lines"][1]["segments"][0]["length"] = value
    with pytest.raises(CaseError) as info:
        case_from_dict(data, source="c.yaml")
    assert info.value.__cause__ is None
    expected = ": beyond any physical magnitude (expected |value| <= 1e+30 in SI units)"
    seg = data["lines"][1]
    assert str(info.value).splitlines() == [
        f"c.yaml: line_types.{name}.diameter = {shown}{expected}",
        f"c.yaml: lines[1] {short_repr(seg['name'], 40)}.segments[0].length = {shown}{expected}"]


def test_largest_physical_numbers_still_load():
    data = load_case_data(OC4)
    name = next(iter(data["line_types"]))
    data["line_types"][name]["ea"] = 1e30  # at the bound: accepted (absurd, but no overflow)
    case_from_dict(data, source="c.yaml")
