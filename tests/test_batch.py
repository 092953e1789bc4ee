"""The batch layer of ``moorsim run`` (issue 12): load-case matrices, tasks, failures, warnings, logs.

References: the geometry of the mooring (line azimuths from the anchor and fairlead
coordinates, by atan2 by hand) for the legs and the headings the matrix expands to; the
lecture's definitions of the load cases (SEED_DATA.md "Lecture": oblique = wind 30 deg and
current 45 deg off the waves, cross = 45 deg and 90 deg); the executors' contract (a failed
task is recorded, the others complete, a task that needs a failed one fails naming it).
"""
from __future__ import annotations

import logging
import math

import numpy as np
import pytest

from moorsim.batch.cluster import SerialExecutor, TaskSpec, open_executor
from moorsim.batch.matrix import expand_load_cases, leg_geometry, line_azimuths_deg
from moorsim.batch.monitor import Monitor
from moorsim.batch.outcome import Outcome, call
from moorsim.case.validation import case_from_dict
from moorsim.errors import CaseError

from test_time_domain_cases import _case

SEA = {"name": "survival", "waves": {"type": "jonswap", "hs": 0.5, "tp": 8.0, "heading_deg": 0.0, "n_components": 40},
       "wind": {"speed": 10.0, "heading_deg": 0.0}, "current": {"speed": 0.5, "heading_deg": 0.0}}


def _matrix_case(load_cases: dict, seas=None) -> "Case":  # noqa: F821
    data = _case("quasi-static")
    td = data["analyses"]["time_domain"]
    td["sea_states"] = seas or [dict(SEA, name="operating"), SEA]
    td["load_cases"] = load_cases
    return case_from_dict(data)


def _spread12() -> dict:
    """A turret with 12 lines in 4 groups of 3, 5 deg apart, the groups at 0, 90, 180, 270 deg."""
    data = _case("quasi-static")
    lines = []
    for g in range(4):
        for k in (-1, 0, 1):
            a = math.radians(90.0 * g + 5.0 * k)
            lines.append({"name": f"L{len(lines) + 1}", "anchor": [330 * math.cos(a), 330 * math.sin(a)],
                          "fairlead": [2 * math.cos(a), 2 * math.sin(a), -3.0],
                          "segments": [{"type": "chain", "length": 360.0}]})
    data["lines"] = lines
    data["analyses"]["time_domain"]["report_lines"] = None
    return data


# ------------------------------------------------------------------ legs and directions
def test_line_azimuths_are_fairlead_to_anchor_directions():
    case = _matrix_case({})
    az = line_azimuths_deg(case)
    for ln in case.lines:
        f = case.body.point_to_global(ln.fairlead)
        want = math.degrees(math.atan2(ln.anchor[1] - f[1], ln.anchor[0] - f[0])) % 360.0
        assert az[ln.name] == pytest.approx(want, abs=1e-12)
    # the box's four corner lines run along the diagonals: 45, 135, 225, 315 deg
    assert [round(az[n], 9) for n in ("L1", "L2", "L3", "L4")] == [45.0, 135.0, 225.0, 315.0]


def test_legs_are_groups_of_lines_numbered_by_their_first_line():
    data = _spread12()
    data["analyses"]["time_domain"]["sea_states"] = [SEA]
    data["analyses"]["time_domain"]["load_cases"] = {}
    case = case_from_dict(data)
    legs = leg_geometry(case, case.analyses.time_domain.load_cases)
    assert legs.lines == [["L1", "L2", "L3"], ["L4", "L5", "L6"], ["L7", "L8", "L9"], ["L10", "L11", "L12"]]
    # the group across 0 deg (355, 0, 5) is one leg; circular means are exact here
    assert np.allclose(legs.azimuths_deg, [0.0, 90.0, 180.0, 270.0], atol=1e-9)
    # a tolerance below the 5 deg spacing makes every line its own leg
    lc = case.analyses.time_domain.load_cases.model_copy(update={"leg_tolerance_deg": 4.0})
    assert len(leg_geometry(case, lc).names) == 12


def test_lecture_matrix_expands_to_the_lecture_headings():
    """Product of 2 sea states x (inline, between) x (collinear, oblique, cross) x conditions."""
    case = _matrix_case({"conditions": [{"name": "intact"},
                                        {"name": "damaged", "kind": "damaged", "lines": ["windward"]},
                                        {"name": "transient", "kind": "transient", "line": "windward",
                                         "break_time": 30.0}]})
    seas = case.analyses.time_domain.sea_states
    mx = expand_load_cases(case, seas)
    assert len(mx) == 2 * 2 * 3
    assert [m.name for m in mx[:3]] == ["operating_inline_collinear", "operating_inline_oblique",
                                        "operating_inline_cross"]
    off = {"collinear": (0.0, 0.0), "oblique": (30.0, 45.0), "cross": (45.0, 90.0)}  # the lecture's
    for m in mx:
        frm = 45.0 if m.coords["direction"] == "inline" else 90.0  # leg 1 at 45 deg; legs 1, 2 bisector 90 deg
        assert m.headings_deg["from"] == pytest.approx(frm)
        waves = (frm + 180.0) % 360.0  # the waves travel away from where they come from
        assert m.sea.waves.heading_deg == pytest.approx(waves)
        w, c = off[m.coords["environment"]]
        assert m.sea.wind.heading_deg == pytest.approx((waves + w) % 360.0)
        assert m.sea.current.heading_deg == pytest.approx((waves + c) % 360.0)
        # levels keep their magnitudes, only the headings turn
        assert m.sea.waves.hs == 0.5 and m.sea.wind.speed == 10.0 and m.sea.current.speed == 0.5
        # the windward line: the one pointing where the environment comes from (L1 at 45 deg; a tie
        # between L1 and L2 at 90 deg goes to the first line)
        assert m.windward_line == "L1"
        labels = [c.label for _, c in m.conditions]
        assert labels == ["intact", "damaged-L1", "transient-L1"]


def test_load_case_table_and_heading_directions():
    case = _matrix_case({"directions": [{"name": "head", "heading_deg": 180.0},
                                        {"name": "leg3", "leg": 3, "offset_deg": 10.0}],
                         "conditions": [{"name": "intact"}, {"name": "damaged", "kind": "damaged", "lines": ["L2"]}],
                         "table": [{"sea_state": "survival", "direction": "head", "environment": "cross"},
                                   {"sea_state": "survival", "direction": "leg3", "environment": "collinear",
                                    "conditions": ["damaged"]}]})
    mx = expand_load_cases(case, case.analyses.time_domain.sea_states)
    assert [m.name for m in mx] == ["survival_head_cross", "survival_leg3_collinear"]
    assert mx[0].sea.waves.heading_deg == pytest.approx(180.0)
    assert mx[0].sea.current.heading_deg == pytest.approx(270.0)
    assert mx[1].headings_deg["from"] == pytest.approx(235.0)  # leg 3 at 225 deg, turned 10 deg
    assert mx[1].windward_line == "L3"
    assert [n for n, _ in mx[0].conditions] == ["intact", "damaged"]
    assert [n for n, _ in mx[1].conditions] == ["damaged"]


@pytest.mark.parametrize("lc, needle", [
    ({"directions": [{"name": "x", "leg": 9}]}, "legs 1..4"),
    ({"directions": [{"name": "x", "between": [1, 3]}]}, "no single bisector"),
    ({"directions": [{"name": "x", "leg": 1, "heading_deg": 0}]}, "exactly one of leg, between, heading_deg"),
    ({"conditions": [{"name": "d", "kind": "damaged", "lines": ["L9"]}]}, "'L9': is not a line"),
    ({"sea_states": ["storm"]}, "'storm': is not a sea state"),
    ({"table": [{"sea_state": "survival", "direction": "sideways", "environment": "cross"}]}, "sideways"),
    ({"environments": [{"name": "a b"}]}, "letters, digits"),
])
def test_bad_matrix_is_named(lc, needle):
    with pytest.raises(CaseError, match=needle):
        case = _matrix_case(lc)
        expand_load_cases(case, case.analyses.time_domain.sea_states)


# ------------------------------------------------------------------ executors, outcomes, monitor
def _ok(x):
    logging.getLogger("moorsim.test").warning("same warning %s", "text")
    return x * 2


def _boom(x):
    raise ValueError(f"bad {x}")


def _plus(a, b=0):
    return a + b


def test_failed_task_is_recorded_the_others_complete_and_dependents_name_it(tmp_path):
    tasks = [TaskSpec("a", _ok, (1,)), TaskSpec("b", _boom, (2,)), TaskSpec("c", _plus, (10,), deps={"b": "a"}),
             TaskSpec("d", _plus, (10,), deps={"b": "b"}), TaskSpec("e", _ok, (5,))]
    mon = Monitor(tmp_path / "moorsim.log", quiet=True)
    mon.start(tasks)
    out = SerialExecutor().run(tasks, mon)
    mon.close()
    assert out["a"].ok and out["a"].value == 2
    assert not out["b"].ok and out["b"].error == "ValueError: bad 2" and "Traceback" in out["b"].traceback
    assert out["c"].ok and out["c"].value == 12  # 10 + a's value
    assert not out["d"].ok and "needs b, which failed: ValueError: bad 2" in out["d"].error
    assert out["e"].ok and out["e"].value == 10
    # the warning raised by two tasks is one distinct warning, counted twice
    assert len(mon.warnings) == 1 and next(iter(mon.warnings.values()))["count"] == 2
    log = (tmp_path / "moorsim.log").read_text()
    assert log.count("same warning text") == 3  # each occurrence, and once in the closing list
    assert "FAILED b" in log and "ValueError: bad 2" in log


def test_task_warnings_are_kept_off_the_console(capsys):
    before = logging.getLogger("moorsim").propagate
    out = call("k", _ok, (3,), {})
    assert out.ok and out.records == [{"level": "WARNING", "logger": "moorsim.test", "template": "same warning %s",
                                       "message": "same warning text", "count": 1}]
    assert "same warning" not in capsys.readouterr().err
    # a task run in process, outside a run, leaves the caller's logging as it found it
    assert logging.getLogger("moorsim").propagate is before


def test_python_warnings_are_collected_and_counted():
    import warnings

    def warn_twice():
        for _ in range(2):
            warnings.warn("deprecated thing", DeprecationWarning)
        return 1

    out = call("w", warn_twice, (), {})
    rec = [r for r in out.records if "deprecated thing" in r["message"]]
    assert len(rec) == 1 and rec[0]["count"] == 2


def test_one_worker_or_one_task_runs_in_process():
    with open_executor(workers=1) as ex:
        assert isinstance(ex, SerialExecutor)
    with open_executor(workers=4, n_tasks=1) as ex:
        assert isinstance(ex, SerialExecutor)
    from moorsim.errors import MoorsimError

    with pytest.raises(MoorsimError, match="--workers 0"):
        with open_executor(workers=0):
            pass


def test_monitor_eta_counts_simulated_time_of_running_tasks():
    tasks = [TaskSpec("r1", _ok, weight=100.0), TaskSpec("r2", _ok, weight=300.0)]
    mon = Monitor(None, quiet=True)
    mon.start(tasks)
    mon.event({"kind": "start", "key": "r2"})
    mon.event({"kind": "time", "key": "r2", "t": 50.0, "duration": 200.0})
    mon.done(Outcome("r1", True, 1))
    assert mon._done == 1 and mon._done_weight == 100.0
    assert mon._running["r2"]["t"] == 50.0  # the timer turns it into 0.25 x 300 of progress
    mon.close()


def test_a_database_from_the_bem_cache_has_the_fingerprint_of_the_fresh_one(tmp_path, monkeypatch):
    """A resumed job loads the database from the BEM cache: its runs must still be reused."""
    import hashlib

    from moorsim.analysis.time_domain.fingerprint import _feed
    from moorsim.jobs.tasks import database_task

    monkeypatch.setenv("MOORSIM_CACHE_DIR", str(tmp_path))
    data = _case("quasi-static")
    data["hydro"]["headings_deg"] = [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0]  # zeros of both signs
    case = case_from_dict(data)
    fresh, cached = database_task(case, None), database_task(case, None)
    assert fresh.attrs["loaded_from_cache"] == 0 and cached.attrs["loaded_from_cache"] == 1

    def digest(ds):
        h = hashlib.sha256()
        _feed(h, ds)
        return h.hexdigest()

    assert digest(fresh) == digest(cached)


def _count_ok(**deps) -> int:
    return sum(1 for o in deps.values() if o.ok)


def test_raw_deps_gives_a_task_its_inputs_outcomes_failed_ones_included(tmp_path):
    """A sea state's figures draw what its runs have left: a failed run does not fail the task."""
    good, bad = Outcome("run:a", True, {"file": "a.nc"}), Outcome("run:b", False, None, error="diverged")
    assert not call("plain", _count_ok, (), {"a": good, "b": bad}).ok  # needs run:b, which failed
    raw = call("figures", _count_ok, (), {"a": good, "b": bad}, raw_deps=True)
    assert raw.ok and raw.value == 1
    mon = Monitor(tmp_path / "moorsim.log", quiet=True)
    tasks = [TaskSpec("run:b", _boom, (1,)), TaskSpec("run:a", _ok, (1,)),
             TaskSpec("figures", _count_ok, deps={"a": "run:a", "b": "run:b"}, raw_deps=True)]
    mon.start(tasks, "in process")
    out = SerialExecutor().run(tasks, mon)
    mon.close()
    assert out["figures"].ok and out["figures"].value == 1 and not out["run:b"].ok
