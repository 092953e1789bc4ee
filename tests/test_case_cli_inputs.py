"""Hostile input at the command line (issue 14, first part): numbers, messages, exit status.

- every option that takes a number rejects NaN and inf (and out-of-range values), naming the option;
- no message loses text: rich would read ``[nan, 0.0]`` or ``[x, y]`` in a message as markup and
  drop it, which gave "(body at )";
- a case whose variant sets a path the case does not have fails at load, in every command;
- ``moorsim run`` writes everything it can, then exits non-zero with a one-line summary of what failed.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from moorsim.jobs import statics as statics_module
from moorsim.jobs.run import failures
from moorsim.case import load_case_data
from moorsim.cli import app
from moorsim.errors import ConvergenceError

ROOT = Path(__file__).resolve().parents[1]
OC4 = ROOT / "tests" / "data" / "oc4_semi.yaml"
runner = CliRunner()

CAT = ["catenary", "--span", "800", "--height", "186", "--length", "835.5", "--weight", "1064", "--ea", "7.5e8"]


def _with(args: list[str], option: str, value: str) -> list[str]:
    args = list(args)
    if option in args:
        args[args.index(option) + 1] = value
    else:
        args += [option, value]
    return args


def _assert_clean_error(res, *needles: str) -> None:
    assert res.exit_code == 1, res.output
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    out = " ".join(res.output.split())  # rich wraps long lines
    assert "Traceback" not in out and "error:" in out
    for needle in needles:
        assert needle in out, out
    for empty in ("()", "( )", " at )", "got ;", "= :"):
        assert empty not in out, out


@pytest.mark.parametrize("option", ["--span", "--height", "--length", "--weight", "--ea", "--cb"])
@pytest.mark.parametrize("value", ["nan", "-inf"])
def test_catenary_numbers_must_be_finite(option, value):
    _assert_clean_error(runner.invoke(app, _with(CAT, option, value)), f"{option} = {float(value)!r}")


def test_catenary_ranges_and_inextensible_line():
    _assert_clean_error(runner.invoke(app, _with(CAT, "--length", "0")), "--length = 0.0 m: expected a finite "
                                                                          "number > 0")
    _assert_clean_error(runner.invoke(app, _with(CAT, "--nodes", "1")), "--nodes = 1: expected a finite number >= 2")
    assert runner.invoke(app, _with(CAT, "--ea", "inf")).exit_code == 0  # EA = inf: an inextensible line


@pytest.mark.parametrize("offset, needle", [
    ("nan,0,0,0,0,0", "--offset 'nan,0,0,0,0,0': surge = nan: expected finite numbers"),
    ("0,0,0,0,0,inf", "--offset '0,0,0,0,0,inf': yaw = inf: expected finite numbers"),
    ("1,2,3", "--offset '1,2,3': expected 6 comma-separated numbers"),
])
def test_statics_offset_is_checked(offset, needle):
    _assert_clean_error(runner.invoke(app, ["statics", str(OC4), "--offset", offset]), needle)


@pytest.mark.parametrize("extra, needle", [
    (["--duration", "nan"], "--duration = nan s"),
    (["--duration", "10", "--ramp", "inf"], "--ramp = inf s"),
    (["--duration", "10", "--dt", "nan"], "--dt = nan s"),
    (["--duration", "10", "--dt", "-1"], "--dt = -1.0 s: expected a finite number > 0"),
    (["--duration", "10", "--stats-from", "nan"], "--stats-from = nan s"),
    (["--duration", "10", "--segments", "0"], "--segments = 0"),
    (["--duration", "10", "--break", "L1:nan"], "--break 'L1:nan': TIME = nan s"),
    (["--duration", "10", "--break", "L1:5:nan"], "--break 'L1:5:nan': TENSION = nan N"),
])
def test_line_dynamics_numbers_are_checked(extra, needle):
    args = ["line-dynamics", str(OC4), "--motion", "surge:1:10"] + extra
    _assert_clean_error(runner.invoke(app, args), needle)


@pytest.mark.parametrize("motion, needle", [
    ("surge:nan:10", "--motion 'surge:nan:10': AMPLITUDE = nan"),
    ("surge:1:inf", "--motion 'surge:1:inf': PERIOD = inf s"),
])
def test_line_dynamics_motion_numbers_are_checked(motion, needle):
    _assert_clean_error(runner.invoke(app, ["line-dynamics", str(OC4), "--motion", motion, "--duration", "10"]),
                        needle)


def test_convert_option_numbers_are_checked(tmp_path):
    res = runner.invoke(app, ["convert", str(OC4), str(tmp_path / "x.dat"), "--option", "dtM=nan"])
    _assert_clean_error(res, "--option dtM = nan: expected a finite number")
    res = runner.invoke(app, ["convert", str(OC4), str(tmp_path / "x.dat"), "--segment-damping", "nan"])
    _assert_clean_error(res, "--segment-damping nan")


def test_brackets_in_messages_are_printed(tmp_path):
    data = load_case_data(OC4)
    data["lines"][0]["anchor"] = [418.8, 725.383, -150.0]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["statics", str(path)])
    _assert_clean_error(res, "anchor = [418.8, 725.383, -150.0]", "give [x, y] to put it there")


# ------------------------------------------------------------------------------------------
# variants checked at load, in every command
# ------------------------------------------------------------------------------------------
def _bad_variant_case(tmp_path: Path) -> Path:
    data = load_case_data(OC4)
    data["analyses"] = {"variants": [{"name": "deeper", "set": {"water.deptth": 210.0}}]}
    path = tmp_path / "variant.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("command", ["statics", "convert", "run"])
def test_bad_variant_fails_at_load(command, tmp_path):
    path = _bad_variant_case(tmp_path)
    out = tmp_path / "out"
    args = {"statics": ["statics", str(path)], "convert": ["convert", str(path), str(tmp_path / "x.yaml")],
            "run": ["run", str(path), "-o", str(out)]}[command]
    _assert_clean_error(runner.invoke(app, args), "variant 'deeper': water.deptth = 210.0: unknown field")
    assert not out.exists()  # run: refused before any work


# ------------------------------------------------------------------------------------------
# moorsim run: a failed part leaves the rest written and the exit status non-zero
# ------------------------------------------------------------------------------------------
def test_run_exits_nonzero_after_a_failed_variant(tmp_path, monkeypatch):
    data = load_case_data(OC4)
    data["analyses"] = {"equilibrium": False,
                        "variants": [{"name": "good", "set": {"lines.*.segments.0.length": 836.0}},
                                     {"name": "stuck", "set": {"lines.*.segments.0.length": 837.0}}]}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    original = statics_module.run_statics_case

    def failing(case, out, label=""):
        if label == "stuck":
            raise ConvergenceError("equilibrium: no convergence after 50 iterations (residual 1.2e3 N)")
        return original(case, out, label)

    monkeypatch.setattr(statics_module, "run_statics_case", failing)
    out = tmp_path / "res"
    res = runner.invoke(app, ["run", str(path), "-o", str(out)])
    _assert_clean_error(res, "failed: variant 'stuck': equilibrium: no convergence",
                        "oc4_semi: 1 part failed (variant 'stuck')")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["failures"] == ["variant 'stuck': equilibrium: no convergence after 50 iterations "
                                   "(residual 1.2e3 N)"]
    assert [v["status"] for v in summary["variants"]] == ["ok", "failed"]
    for f in ("statics.nc", "profiles.nc", "variants/good/statics.nc"):  # the rest is written
        assert (out / f).stat().st_size > 0


def test_run_exits_zero_when_everything_ran(tmp_path):
    data = load_case_data(OC4)
    data["analyses"] = {"equilibrium": False}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["run", str(path), "-o", str(tmp_path / "res")])
    assert res.exit_code == 0, res.output
    assert json.loads((tmp_path / "res" / "summary.json").read_text())["failures"] == []


def test_failures_lists_every_part():
    summary = {
        "variants": [{"name": "a", "status": "ok"}, {"name": "b", "status": "failed", "error": "boom\nmore"}],
        "frequency": {"base": {"sea_states": [{"name": "s1", "status": "ok"},
                                              {"name": "s2", "status": "failed", "error": "no database"}]},
                      "variants": [{"label": "b", "status": "failed", "error": "bad"},
                                   {"label": "c", "status": "ok",
                                    "sea_states": [{"name": "s1", "status": "failed", "error": "nan"}]}]},
        "time_domain": {"sea_states": [{"name": "storm", "status": "ok",
                                        "decay": [{"dof": "heave", "period_s": 17.0},
                                                  {"dof": "pitch", "status": "failed", "error": "too short"}]},
                                       {"name": "calm", "status": "failed", "error": "unstable at t = 12 s"}],
                        "variants": [{"name": "b", "status": "failed", "error": "no hydro"},
                                     {"name": "c", "status": "failed",
                                      "sea_states": [{"name": "storm", "status": "failed", "error": "x"}]}],
                        "summary_error": "no runs"},
        "mesh_convergence": {"status": "failed", "error": "GCI order runs away"},
        "fatigue": {"time_domain": {"status": "ok", "sea_states": [
            {"name": "ss3", "status": "ok"}, {"name": "ss4", "status": "failed", "error": "no database"}]}},
    }
    assert failures(summary) == [
        "variant 'b': boom",
        "frequency domain sea state 's2': no database",
        "frequency domain variant 'b': bad",
        "frequency domain variant 'c' sea state 's1': nan",
        "time domain sea state 'storm' decay test pitch: too short",
        "time domain sea state 'calm': unstable at t = 12 s",
        "time domain variant 'b': no hydro",
        "time domain variant 'c' sea state 'storm': x",
        "time domain summary tables: no runs",
        "BEM mesh convergence: GCI order runs away",
        "fatigue sea state 'ss4': no database",
    ]
    assert failures({"frequency": {"status": "failed", "error": "no hull"}}) == ["frequency domain: no hull"]
    assert failures({"fatigue": {"status": "failed", "error": "no scatter"}}) == ["fatigue: no scatter"]
    assert failures({"paper_tables": {"status": "ok", "tables": [{"name": "t1", "status": "ok"},
                                                                 {"name": "t2", "status": "failed", "error": "no runs"}]},
                     "verdict": {"status": "failed", "error": "no checks\nmore"}}) == [
        "paper table 't2': no runs", "verdict: no checks"]
    assert failures({"paper_tables": {"status": "failed"}}) == ["paper tables: failed"]


def test_an_internal_error_is_one_line_with_status_2(monkeypatch):
    import moorsim.case

    def broken(*args, **kwargs):
        raise TypeError("unsupported operand type(s) for +: 'NoneType' and 'float'")

    monkeypatch.setattr(moorsim.case, "load_case", broken)
    res = runner.invoke(app, ["statics", str(OC4)])
    assert res.exit_code == 2 and isinstance(res.exception, SystemExit)
    out = " ".join(res.output.split())
    assert out == ("error: internal error TypeError: unsupported operand type(s) for +: 'NoneType' and 'float'; "
                   "this is a bug in moorsim, please report it (MOORSIM_DEBUG=1 shows the traceback)")
    monkeypatch.setenv("MOORSIM_DEBUG", "1")
    assert isinstance(runner.invoke(app, ["statics", str(OC4)]).exception, TypeError)
